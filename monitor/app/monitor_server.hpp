#pragma once
// satyrr_monitor's web server (cpp-httplib): the page, Debian's dygraphs, one JSON snapshot
// and the server-sent event stream of snapshots at http.push_rate_hz.
//   GET /                 the page (monitor/web/index.html, built into the binary)
//   GET /events           text/event-stream, one "snapshot" event (JSON) per period
//   GET /snapshot.json    the snapshot now
//   GET /dygraph.min.js, /dygraph.min.css   from http.dygraphs_dir
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "monitor_config.hpp"
#include "satyrr/monitor/monitor_snapshot.hpp"

namespace httplib {
class Server;
}

namespace satyrr::monitor {

class MonitorServer {
 public:
  using SnapshotFn = std::function<MonitorSnapshot()>;
  // Reads the dygraphs files (a missing one is a std::runtime_error naming it).
  MonitorServer(const HttpConfig& cfg, SnapshotFn snapshot);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  // Binds cfg.address:cfg.port (false when it cannot) ...
  bool bind();
  // ... and serves until stop() (blocks; run it on its own thread).
  void serve();
  void stop();
  std::string url() const;

 private:
  HttpConfig cfg_;
  SnapshotFn snapshot_;
  std::string dygraph_js_, dygraph_css_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> stopping_{false};
};

// The page (generated from monitor/web/index.html).
extern const char* const kMonitorPage;

}  // namespace satyrr::monitor
