#pragma once
// `satyrr_bag export --csv DIR BAG`: one CSV per topic (DIR/<topic with '/' as '_'>.csv),
// decoded by the bag's stored IDL (cdr_decoder.hpp): columns recv_stamp_realtime_ns,
// source_stamp_realtime_ns, then every field (units in the IDL names, e.g. velocity_mps;
// nested as header.seq; arrays one column per element, force_n[0]). Files mode 0600.
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/recorder/bag_reader.hpp"

namespace satyrr::recorder {

struct CsvExportTopic {
  std::string topic;
  std::string file;
  std::uint64_t rows = 0;
  std::uint64_t undecodable = 0;
};

// False and `error` when the bag cannot be read, DIR cannot be written or a topic's
// definition is missing.
bool export_csv(const BagReader& bag, const std::string& dir, std::vector<CsvExportTopic>& out,
                std::string& error);
std::string csv_file_name(const std::string& topic);

}  // namespace satyrr::recorder
