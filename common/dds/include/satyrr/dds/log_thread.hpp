#pragma once
// Fast DDS's log thread starts on the first log entry (Log::QueueLog), on whichever thread
// logs it, and inherits that thread's scheduling: a warning logged from inside a write on the
// loop thread would start it at the loop's SCHED_FIFO priority and CPU. start_log_thread()
// starts it now, from the calling thread (the agents' DDS set-up thread), with a private
// entry that a category filter keeps from being printed. Setup only.
namespace satyrr::dds {

void start_log_thread();

}  // namespace satyrr::dds
