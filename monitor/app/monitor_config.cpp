#include "monitor_config.hpp"

#include <arpa/inet.h>

#include "satyrr/agent/agent_config.hpp"
#include "satyrr/common/config_reader.hpp"

namespace satyrr::monitor {

namespace {

HttpConfig parse_http_config(config::ConfigSection s) {
  HttpConfig c;
  c.address = s.string("address", c.address);
  in_addr a{};
  if (inet_pton(AF_INET, c.address.c_str(), &a) != 1)
    s.fail("address", "must be an IPv4 address (got '" + c.address + "')");
  c.port = static_cast<int>(s.integer("port", c.port, 1, 65535));
  c.push_rate_hz = s.number("push_rate_hz", c.push_rate_hz, Range::closed(1.0, 50.0));
  c.dygraphs_dir = s.string("dygraphs_dir", c.dygraphs_dir);
  s.finish();
  return c;
}

}  // namespace

MonitorConfig load_monitor_config(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  config::ConfigSection root = config::ConfigSection::load_file(path, overrides);
  MonitorConfig c;
  const std::string dir = agent::config_dir_of(root.file());
  c.dds = dds::parse_dds_config(root.section("dds"), dir);
  c.dds.security = dds::parse_security_config(root.section("security"), dir);
  c.http = parse_http_config(root.section("http"));
  root.finish();
  return c;
}

}  // namespace satyrr::monitor
