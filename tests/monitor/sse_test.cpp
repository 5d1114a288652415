// Server-sent events framing: event field, one data field per line, blank line dispatches.
#include "satyrr/monitor/sse.hpp"

#include <gtest/gtest.h>

namespace satyrr::monitor {
namespace {

TEST(SseEvent, when_one_line_of_data_expect_event_data_and_blank_line) {
  EXPECT_EQ(sse_event("snapshot", "{\"a\":1}"), "event: snapshot\ndata: {\"a\":1}\n\n");
}

TEST(SseEvent, when_no_event_name_expect_data_only) {
  EXPECT_EQ(sse_event("", "x"), "data: x\n\n");
}

TEST(SseEvent, when_data_has_lf_crlf_and_cr_line_ends_expect_one_data_field_per_line) {
  EXPECT_EQ(sse_event("e", "a\nb\r\nc\rd"), "event: e\ndata: a\ndata: b\ndata: c\ndata: d\n\n");
}

TEST(SseEvent, when_data_ends_with_newline_expect_trailing_empty_data_field) {
  EXPECT_EQ(sse_event("e", "a\n"), "event: e\ndata: a\ndata: \n\n");
}

TEST(SseEvent, when_event_name_has_newline_expect_it_cannot_end_the_field) {
  EXPECT_EQ(sse_event("a\nb", "x"), "event: a b\ndata: x\n\n");
}

TEST(SseComment, when_comment_expect_colon_line_and_blank_line) {
  EXPECT_EQ(sse_comment("keepalive"), ": keepalive\n\n");
  EXPECT_EQ(sse_comment("a\nb"), ": a b\n\n");
}

}  // namespace
}  // namespace satyrr::monitor
