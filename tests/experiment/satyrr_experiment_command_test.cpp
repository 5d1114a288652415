// The command end to end: satyrr_experiment writes report.md, the tables and a run's trace
// (CSV and a bag that satyrr_bag reads), and satyrr_plot --experiment draws the figures the
// report links.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "satyrr/topics/topic_table.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(SatyrrExperimentCommand,
     when_one_combination_runs_with_out_expect_report_tables_trace_bag_and_figures) {
  const std::string dir = ::testing::TempDir() + "/satyrr_experiment_command";
  std::filesystem::remove_all(dir);
  const std::string run = std::string(SATYRR_EXPERIMENT) +
                          " --course cone --input joystick --mapping velocity --pilot a --runs 1 "
                          "--max-attempts 2 --out " +
                          dir + " > " + dir + ".log 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << slurp(dir + ".log");
  const std::string report = slurp(dir + "/report.md");
  EXPECT_NE(report.find("| joystick-velocity-cone | "), std::string::npos) << report;
  EXPECT_NE(report.find("![paths](paths.png)"), std::string::npos);
  EXPECT_NE(slurp(dir + "/results.csv").find("joystick-velocity-cone,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/runs/joystick-velocity-cone-run1.csv"));
  const std::string bag = dir + "/runs/joystick-velocity-cone-run1.bag";
  ASSERT_TRUE(std::filesystem::exists(bag)) << "the first successful run keeps a bag";
  const std::string info =
      std::string(SATYRR_BAG) + " info " + bag + " > " + dir + "/info.txt 2>&1";
  ASSERT_EQ(std::system(info.c_str()), 0) << slurp(dir + "/info.txt");
  EXPECT_NE(slurp(dir + "/info.txt").find(satyrr::topics::dds_name(satyrr::topics::kRobotState)),
            std::string::npos);
  const std::string plot =
      std::string(SATYRR_PLOT) + " --experiment " + dir + " > " + dir + "/plot.txt 2>&1";
  ASSERT_EQ(std::system(plot.c_str()), 0) << slurp(dir + "/plot.txt");
  for (const char* png : {"paths.png", "single_run.png", "ct.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir + "/" + png), 1000U) << png;
  }
}

}  // namespace
