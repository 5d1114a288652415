#include "satyrr/dds/log_thread.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <regex>

namespace satyrr::dds {
namespace {
constexpr const char* kStartCategory = "satyrr.start_log_thread";
}  // namespace

void start_log_thread() {
  using eprosima::fastdds::dds::Log;
  // Every category passes but ours (Fast DDS 2.9.1 has no filter other than this global one,
  // and nothing else in SATYRR sets it).
  Log::SetCategoryFilter(std::regex(std::string("^(?!") + kStartCategory + "$)"));
  // The first entry starts the thread (Log::QueueLog); Flush() waits until it consumed it.
  Log::QueueLog("start", Log::Context{__FILE__, __LINE__, __func__, kStartCategory},
                Log::Kind::Info);
  Log::Flush();
}

}  // namespace satyrr::dds
