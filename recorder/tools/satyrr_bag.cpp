// satyrr_bag: reads bags of satyrr_record.
//   satyrr_bag info BAG                 topics, counts, rates, duration, sequence gaps
//   satyrr_bag export --csv DIR BAG     one CSV per topic, every field, units in the names
//   satyrr_bag replay BAG [options]     the recorded commands into a simulated robot (replay.hpp)
// Exit: 0 done, 1 the bag could not be read / replay failed, 2 bad command line.
#include <CLI/CLI.hpp>
#include <iostream>

#include "satyrr/recorder/bag_info.hpp"
#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/recorder/csv_export.hpp"
#include "satyrr/recorder/replay_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"satyrr_bag: inspect, export and replay SATYRR bags"};
  app.require_subcommand(1);
  std::string bag_path;
  std::string csv_dir;
  auto* info =
      app.add_subcommand("info", "topics, counts, rates, duration and sequence gaps of a bag");
  info->add_option("BAG", bag_path, "bag folder or .db3 file")->required();
  auto* exp = app.add_subcommand("export", "decode every topic into CSV files");
  exp->add_option("--csv", csv_dir, "output folder (created)")->required();
  exp->add_option("BAG", bag_path, "bag folder or .db3 file")->required();
  satyrr::recorder::ReplayOptions replay_opts;
  auto* replay =
      app.add_subcommand("replay", "play the recorded command stream into a simulated robot");
  satyrr::recorder::add_replay_options(*replay, replay_opts);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*replay) return satyrr::recorder::replay_main(replay_opts);

  satyrr::recorder::BagReader bag;
  std::string error;
  if (!bag.open(bag_path, error)) {
    std::cerr << "satyrr_bag: " << error << "\n";
    return 1;
  }
  if (*info) {
    satyrr::recorder::BagInfo bi;
    if (!satyrr::recorder::bag_info(bag, bi, error)) {
      std::cerr << "satyrr_bag: " << error << "\n";
      return 1;
    }
    std::cout << satyrr::recorder::format_bag_info(bi);
    return 0;
  }
  std::vector<satyrr::recorder::CsvExportTopic> topics;
  if (!satyrr::recorder::export_csv(bag, csv_dir, topics, error)) {
    std::cerr << "satyrr_bag: " << error << "\n";
    return 1;
  }
  for (const auto& t : topics) {
    std::cout << t.file << ": " << t.rows << " rows"
              << (t.undecodable ? ", " + std::to_string(t.undecodable) + " undecodable" : "")
              << "\n";
  }
  return 0;
}
