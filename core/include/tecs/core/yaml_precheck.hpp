#pragma once
// What the project's YAML files are refused for before yaml-cpp reads them: input on which
// Debian's yaml-cpp 0.7 never returns. The fuzzer found it (docs/quality.md): a ',' (YAML's
// flow-entry indicator) where a block node starts, e.g. the three bytes ", b", loops forever in
// YAML::LoadAll. Outside [ ] and { } no YAML node may begin with ','; the only valid YAML a
// line starting with one could be is the continuation of a multi-line plain scalar, which no
// TECS file uses (long texts are block scalars, `>` or `|`). So a line whose first character
// after its indentation, and after any "- ", "? " or ": " indicators, is ',' outside a flow
// collection, a quoted scalar and a block scalar's content is refused with its line and column.
// So is a control character YAML does not allow in a stream (any below 0x20 but tab, line feed
// and carriage return, and DEL): a ',' after NUL bytes also made yaml-cpp loop. To know where
// nodes begin, the check follows quotes, flow collections, block scalars and the continuation
// lines of plain scalars (a line indented past the collection holding a plain scalar that ended
// the line before, as yaml-cpp reads it), and refuses the other forms that hang yaml-cpp:
// text after a quoted scalar or flow collection, and explicit keys (docs/scenarios.md).

#include <string>

namespace tecs::core {

//! Throws YamlError(file, line, column, "", ...) at the first such ',' or control character.
//! Linear in the text.
void refuse_yaml_that_hangs_the_parser(const std::string& text, const std::string& file);

}  // namespace tecs::core
