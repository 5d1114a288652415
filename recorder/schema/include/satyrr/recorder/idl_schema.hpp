#pragma once
// The subset of OMG IDL 4 that idl/ uses, parsed at run time: modules, @final structs, enums,
// fixed-size arrays, bounded strings, primitive types; consts, #include lines and annotations
// are read past. A bag stores each type's IDL text (rosbag2 `message_definitions`, encoding
// ros2idl), so a reader decodes a bag with nothing but the bag: the definition it was
// recorded with, whatever fields a later IDL adds (cdr_decoder.hpp). Pure: no I/O.
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace satyrr::recorder {

enum class IdlKind {
  boolean,
  octet,
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  int64,
  uint64,
  float32,
  float64,
  string,
  enumeration,
  structure
};

struct IdlField {
  std::string name;
  IdlKind kind = IdlKind::int32;
  std::string type_name;         // scoped name of the enum or struct (kind enumeration / structure)
  std::size_t string_bound = 0;  // string<N>: N (0: unbounded)
  std::vector<std::size_t> dims;  // fixed array dimensions, outermost first
};

struct IdlStruct {
  std::string name;  // fully scoped, e.g. "satyrr_v2_msgs::msg::dds_::TeleopCommand_"
  std::vector<IdlField> fields;
};

struct IdlEnum {
  std::string name;
  std::vector<std::string> values;  // in declaration order: value i is enumerator i
};

// A definition error: the line (1-based, in the parsed text) and what was wrong.
struct IdlParseError : std::runtime_error {
  IdlParseError(int line, const std::string& what);
  int line;
};

class IdlSchema {
 public:
  // Adds every struct and enum of `text` (one or more IDL files, e.g. a ros2idl complete
  // definition). Throws IdlParseError.
  void add(const std::string& text);
  // A rosbag2 "ros2idl" complete definition: parts separated by a line of 80 '=' and a line
  // "IDL: <resource name>", in any order (a part may use types of a later one).
  void add_ros2idl(const std::string& text);
  // By fully scoped name ("satyrr_v2_msgs::msg::dds_::RobotState_") or by its rosbag2 resource form
  // ("satyrr_v2_msgs/msg/dds_/RobotState_"); nullptr when unknown.
  const IdlStruct* find_struct(const std::string& name) const;
  const IdlEnum* find_enum(const std::string& name) const;

 private:
  std::map<std::string, IdlStruct> structs_;
  std::map<std::string, IdlEnum> enums_;
};

// "satyrr_v2_msgs/msg/dds_/RobotState_" <-> "satyrr_v2_msgs::msg::dds_::RobotState_".
std::string scoped_from_resource(const std::string& resource);
std::string resource_from_scoped(const std::string& scoped);

}  // namespace satyrr::recorder
