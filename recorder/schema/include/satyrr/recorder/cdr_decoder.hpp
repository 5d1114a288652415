#pragma once
// Decodes one plain-CDR (XCDR1, what Fast DDS 2.9 writes for every idl/ type) sample by its
// IDL definition into one text value per leaf field, in declaration order: nested structs
// flattened with '.', arrays one column per element (`force_n[0]`), enums as their numeric
// wire value, booleans 0/1, floating point with enough digits to round-trip (%.17g).
// The payload includes its 4-byte encapsulation header (CDR_LE or CDR_BE). Pure.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/recorder/idl_schema.hpp"

namespace satyrr::recorder {

// The column names of `type` (a struct of `schema`), e.g. "header.seq", "force_n[2]".
// Throws std::invalid_argument for an unknown type.
std::vector<std::string> cdr_columns(const IdlSchema& schema, const std::string& type);

struct CdrDecodeResult {
  bool ok = false;
  std::string error;         // why not, when !ok
  std::size_t consumed = 0;  // payload bytes read, header included
};
// Fills `values` (one per column of cdr_columns, same order).
CdrDecodeResult decode_cdr(const IdlSchema& schema, const std::string& type,
                           const std::uint8_t* data, std::size_t size,
                           std::vector<std::string>& values);

}  // namespace satyrr::recorder
