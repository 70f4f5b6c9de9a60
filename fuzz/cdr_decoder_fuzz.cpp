// The CDR decoder on any bytes, by every struct type of the project's own tecs.idl: the first
// byte picks the type, the rest is the sample (encapsulation header and body). Fields, or a
// DecodeError naming the offset and the field. Any other exception, a crash, a hang or an
// allocation past libFuzzer's limit is a finding.
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "fuzz_input.hpp"
#include "tecs/cdr/cdr_decoder.hpp"

namespace {
std::vector<std::unique_ptr<tecs::cdr::CdrDecoder>> make_decoders() {
  std::ifstream in(std::string(TECS_SOURCE_DIR) + "/idl/tecs.idl");
  std::stringstream text;
  text << in.rdbuf();
  const tecs::cdr::IdlSchema schema = tecs::cdr::IdlSchema::parse(text.str(), "tecs.idl");
  std::vector<std::unique_ptr<tecs::cdr::CdrDecoder>> decoders;
  for (const auto& [name, s] : schema.structs()) decoders.push_back(std::make_unique<tecs::cdr::CdrDecoder>(schema, name));
  return decoders;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto decoders = make_decoders();
  if (size == 0) return 0;
  const auto& decoder = *decoders[data[0] % decoders.size()];
  try {
    const std::vector<tecs::cdr::Field> fields = decoder.decode(std::span(reinterpret_cast<const std::byte*>(data + 1), size - 1));
    for (const auto& f : fields) (void)f.value.to_string();
  } catch (const tecs::cdr::DecodeError&) {
  }
  return 0;
}
