// satyrr_monitor: the live web monitor. A subscribe-only DDS participant (no DataWriter; the
// "monitor" identity under DDS Security) serving a page with live charts over server-sent
// events. Thin main: parse, build, serve until SIGINT/SIGTERM or --duration.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <thread>

#include "monitor_config.hpp"
#include "monitor_dds_edge.hpp"
#include "monitor_server.hpp"
#include "satyrr/agent/guarded_main.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/common/clock.hpp"

int main(int argc, char** argv) {
  using namespace satyrr;
  agent::block_shutdown_signals();
  return agent::guarded_main("satyrr_monitor", [&]() -> int {
    CLI::App app{
        "SATYRR live web monitor: reads the robot's and the HMI's topics, serves a page "
        "(read-only)"};
    std::string config_path = "/etc/satyrr/monitor.yaml";
    std::vector<std::string> overrides;
    int domain_id = -1;
    int port = 0;
    double duration_s = 0.0;
    app.add_option("-c,--config", config_path, "YAML config file")->capture_default_str();
    app.add_option("--domain-id", domain_id, "DDS domain id (overrides dds.domain_id)")
        ->check(CLI::Range(0, 232));
    app.add_option("--port", port, "HTTP port (overrides http.port)")->check(CLI::Range(1, 65535));
    app.add_option("--duration", duration_s, "seconds to run (0: until SIGINT/SIGTERM)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--set", overrides, "override a config key: key.path=value (YAML value)");
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = app.exit(e);
      return rc == 0 ? 0 : static_cast<int>(agent::kExitConfigError);
    }

    monitor::MonitorConfig cfg;
    try {
      cfg = monitor::load_monitor_config(config_path, overrides);
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "satyrr_monitor: config error: %s\n", e.what());
      return agent::kExitConfigError;
    }
    if (domain_id >= 0) cfg.dds.domain_id = domain_id;
    if (port > 0) cfg.http.port = port;
    if (!cfg.dds.security.enabled)
      std::fprintf(stderr, "satyrr_monitor: WARNING: no DDS Security (security.enabled: false)\n");

    const std::int64_t start = mono_now_ns();
    monitor::MonitorDdsEdge edge(cfg.dds);
    monitor::MonitorServer server(cfg.http, [&] { return edge.snapshot(mono_now_ns(), start); });
    if (!server.bind()) {
      std::fprintf(stderr, "satyrr_monitor: cannot listen on %s:%d\n", cfg.http.address.c_str(),
                   cfg.http.port);
      return agent::kExitRuntimeError;
    }
    std::printf("satyrr_monitor: DDS domain %d, serving %s (read-only: %zu readers, %zu writers)\n",
                cfg.dds.domain_id, server.url().c_str(), edge.reader_count(), edge.writer_count());
    std::fflush(stdout);
    std::thread http([&] { server.serve(); });
    for (;;) {
      const int sig = agent::wait_for_shutdown_signal(200);
      if (sig != 0) break;
      if (duration_s > 0.0 && static_cast<double>(mono_now_ns() - start) * 1e-9 >= duration_s)
        break;
    }
    server.stop();
    http.join();
    std::printf("satyrr_monitor: stopped\n");
    return agent::kExitOk;
  });
}
