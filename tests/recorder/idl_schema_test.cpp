// The run-time IDL parser and CDR decoder (recorder/schema) on the IDL subset of idl/.
#include "satyrr/recorder/idl_schema.hpp"

#include <gtest/gtest.h>

#include "satyrr/recorder/cdr_decoder.hpp"

namespace {

using satyrr::recorder::cdr_columns;
using satyrr::recorder::decode_cdr;
using satyrr::recorder::IdlParseError;
using satyrr::recorder::IdlSchema;

const char* const kIdl = R"(
#include "Other.idl"
// comment
module a { module b {
@final enum Mode { MODE_X, MODE_Y };
const uint32 BITS = 1 << 3;
@final struct Inner { uint64 id; uint32 seq; };
/* block
   comment */
@final struct Outer {
  Inner header;
  @key uint8 small;
  double v_mps[2];
  Mode mode;
  boolean flag;
  string<8> name;
  int64 t_ns;
};
}; };
)";

TEST(IdlSchema, when_idl_has_nested_structs_arrays_enums_and_strings_expect_flattened_columns) {
  IdlSchema s;
  s.add(kIdl);
  const auto cols = cdr_columns(s, "a::b::Outer");
  const std::vector<std::string> want = {"header.id", "header.seq", "small", "v_mps[0]", "v_mps[1]",
                                         "mode",      "flag",       "name",  "t_ns"};
  EXPECT_EQ(cols, want);
  EXPECT_NE(s.find_struct("a/b/Outer"), nullptr);
  EXPECT_EQ(s.find_enum("a::b::Mode")->values.size(), 2U);
}

TEST(IdlSchema, when_a_type_is_unknown_expect_a_parse_error_naming_its_line) {
  IdlSchema s;
  try {
    s.add("module m {\n@final struct S {\n  Missing x;\n};\n};\n");
    FAIL() << "no error";
  } catch (const IdlParseError& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_NE(std::string(e.what()).find("Missing"), std::string::npos);
  }
}

TEST(IdlSchema, when_ros2idl_parts_come_in_any_order_expect_every_type_resolved) {
  const std::string rule(80, '=');
  IdlSchema s;
  s.add_ros2idl(rule + "\nIDL: m/Top\nmodule m { struct Top { Base b; }; };\n" + rule +
                "\nIDL: m/Base\nmodule m { struct Base { int32 x; }; };\n");
  EXPECT_EQ(cdr_columns(s, "m/Top"), std::vector<std::string>{"b.x"});
}

TEST(CdrDecoder, when_fields_need_alignment_expect_xcdr1_offsets_from_the_header) {
  IdlSchema s;
  s.add("module m { struct S { boolean f; double d; uint16 u; string<4> t; }; };");
  // header | f @0 | pad to 8 | d @8 | u @16 | pad to 20 | len @20 | "ab\0"
  std::vector<std::uint8_t> b = {0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  const double d = 2.5;
  const auto* dp = reinterpret_cast<const std::uint8_t*>(&d);
  b.insert(b.end(), dp, dp + 8);
  b.insert(b.end(), {7, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0});
  std::vector<std::string> v;
  const auto r = decode_cdr(s, "m::S", b.data(), b.size(), v);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(v, (std::vector<std::string>{"1", "2.5", "7", "ab"}));
  EXPECT_EQ(r.consumed, b.size());
}

TEST(CdrDecoder, when_the_sample_is_short_expect_an_error_not_a_crash) {
  IdlSchema s;
  s.add("module m { struct S { uint64 a; uint64 b; }; };");
  const std::vector<std::uint8_t> b = {0, 1, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<std::string> v;
  const auto r = decode_cdr(s, "m::S", b.data(), b.size(), v);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("too short"), std::string::npos);
}

TEST(CdrDecoder, when_the_encapsulation_is_not_plain_cdr_expect_it_refused) {
  IdlSchema s;
  s.add("module m { struct S { uint32 a; }; };");
  const std::vector<std::uint8_t> b = {0, 0x07, 0, 0, 1, 0, 0, 0};  // XCDR2 delimited
  std::vector<std::string> v;
  EXPECT_FALSE(decode_cdr(s, "m::S", b.data(), b.size(), v).ok);
}

}  // namespace
