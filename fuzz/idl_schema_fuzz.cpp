// The IDL schema parser on any text: a schema, or a SchemaError naming SOURCE:LINE:COL. Any
// other exception, a crash, a hang or an allocation past libFuzzer's limit is a finding.
#include "fuzz_input.hpp"
#include "tecs/cdr/idl_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const tecs::cdr::IdlSchema schema = tecs::cdr::IdlSchema::parse(tecs::fuzz::as_text(data, size), "fuzz.idl");
    for (const auto& [name, s] : schema.structs()) (void)schema.find_struct(name);
  } catch (const tecs::cdr::SchemaError&) {
  }
  return 0;
}
