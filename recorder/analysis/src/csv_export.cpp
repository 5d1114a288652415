#include "satyrr/recorder/csv_export.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <memory>

#include "satyrr/recorder/cdr_decoder.hpp"
#include "satyrr/recorder/idl_schema.hpp"

namespace satyrr::recorder {

std::string csv_file_name(const std::string& topic) {
  std::string s;
  for (const char c : topic) s += (c == '/' || c == ' ') ? '_' : c;
  return s + ".csv";
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

struct TopicOut {
  IdlSchema schema;
  std::unique_ptr<std::FILE, FileCloser> file;
  std::vector<std::string> values;
};

}  // namespace

bool export_csv(const BagReader& bag, const std::string& dir, std::vector<CsvExportTopic>& out,
                std::string& error) {
  out.clear();
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
    error = dir + ": " + std::strerror(errno);
    return false;
  }
  std::vector<TopicOut> t(bag.topics().size());
  for (std::size_t i = 0; i < bag.topics().size(); ++i) {
    const auto& topic = bag.topics()[i];
    CsvExportTopic e{topic.name, dir + "/" + csv_file_name(topic.name), 0, 0};
    const std::string def = bag.definition(topic.type);
    if (def.empty()) {
      error = topic.name + ": the bag stores no ros2idl definition of " + topic.type;
      return false;
    }
    std::vector<std::string> cols;
    try {
      t[i].schema.add_ros2idl(def);
      cols = cdr_columns(t[i].schema, topic.type);
    } catch (const std::exception& ex) {
      error = topic.type + ": stored definition: " + ex.what();
      return false;
    }
    const int fd = ::open(e.file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) {
      error = e.file + ": " + std::strerror(errno);
      return false;
    }
    t[i].file.reset(::fdopen(fd, "w"));
    std::fputs("recv_stamp_realtime_ns,source_stamp_realtime_ns", t[i].file.get());
    for (const auto& c : cols) std::fprintf(t[i].file.get(), ",%s", c.c_str());
    std::fputc('\n', t[i].file.get());
    out.push_back(e);
  }
  const bool ok = bag.for_each(
      [&](const BagMessage& m) {
        TopicOut& o = t[m.topic];
        if (!decode_cdr(o.schema, bag.topics()[m.topic].type, m.data, m.size, o.values).ok) {
          ++out[m.topic].undecodable;
          return true;
        }
        std::fprintf(o.file.get(), "%" PRId64 ",%" PRId64, m.recv_stamp_ns, m.source_stamp_ns);
        for (const auto& v : o.values) {
          std::fputc(',', o.file.get());
          std::fputs(v.c_str(), o.file.get());
        }
        std::fputc('\n', o.file.get());
        ++out[m.topic].rows;
        return true;
      },
      error);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].file && std::fflush(t[i].file.get()) != 0 && ok) {
      error = out[i].file + ": " + std::strerror(errno);
      return false;
    }
  }
  return ok;
}

}  // namespace satyrr::recorder
