// The YAML text yaml-cpp 0.7 never returns on (found by scenario_fuzz, docs/quality.md) is
// refused before it reaches yaml-cpp, with its line and column; everything the project ships,
// and the places a ',' may begin a line in valid YAML (flow collections, quoted and block
// scalars, comments), still reads.
#include <filesystem>

#include <gtest/gtest.h>

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/core/yaml_reader.hpp"
#include "tree_paths.hpp"

namespace tecs::core {
namespace {

namespace fs = std::filesystem;

//! "(parsed)" or the refusal's what().
std::string outcome(const std::string& yaml) {
  try {
    YamlNode::parse(yaml, "t.yaml");
  } catch (const YamlError& e) {
    return e.what();
  }
  return "(parsed)";
}

// Each of these made YAML::LoadAll loop forever (checked by hand with a 3 s timeout on
// yaml-cpp 0.7.0): now a refusal at the comma.
TEST(YamlPrecheck, InputThatHangsYamlCppIsRefusedAtItsComma) {
  const std::string why = ": ',' cannot begin a value outside [ ] or { }";
  EXPECT_EQ(outcome(", b").rfind("t.yaml:1:1" + why, 0), 0u) << outcome(", b");
  EXPECT_EQ(outcome("  , b").rfind("t.yaml:1:3" + why, 0), 0u);
  EXPECT_EQ(outcome("\t, b").rfind("t.yaml:1:2" + why, 0), 0u);
  EXPECT_EQ(outcome("- a\n, b").rfind("t.yaml:2:1" + why, 0), 0u);
  EXPECT_EQ(outcome("---\n, b").rfind("t.yaml:2:1" + why, 0), 0u);
  EXPECT_EQ(outcome("key: value\n---\n, b").rfind("t.yaml:3:1" + why, 0), 0u);
  EXPECT_EQ(outcome("- , b").rfind("t.yaml:1:3" + why, 0), 0u);
  // A quote inside a plain scalar opens nothing: ` ?":` is the key `?"`, and the ',' after it
  // begins a value (scenario_fuzz's hour-long run; yaml-cpp looped allocating, 2 GB in 10 min).
  EXPECT_EQ(outcome(" ?\":\n,").rfind("t.yaml:2:1" + why, 0), 0u) << outcome(" ?\":\n,");
  EXPECT_EQ(outcome("a: it\"s\n, b").rfind("t.yaml:2:1" + why, 0), 0u) << outcome("a: it\"s\n, b");
  EXPECT_EQ(outcome("-\"x\n, b").rfind("t.yaml:2:1" + why, 0), 0u) << outcome("-\"x\n, b");
  // The fuzzer's own input (377 bytes) and its reduction, kept in fuzz/regressions.
  const fs::path regressions = tecs::testing::source_dir() / "fuzz" / "regressions";
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang.yaml")).rfind("t.yaml:4:1" + why, 0), 0u)
      << outcome(read_text_file(regressions / "scenario_yaml_cpp_hang.yaml"));
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_minimal.yaml")).rfind("t.yaml:1:1" + why, 0), 0u);
  // (the fuzzer's input also holds a control character, before the comma)
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_2.yaml")).rfind("t.yaml:1:23: control character 0x19", 0), 0u)
      << outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_2.yaml"));
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_2_minimal.yaml")).rfind("t.yaml:2:1" + why, 0), 0u);
  // A control character YAML does not allow: "\0\0\0," also looped (the hour-long run's second
  // finding, 30 bytes, in fuzz/regressions).
  EXPECT_EQ(outcome(std::string("\0\0\0,", 4)), "t.yaml:1:1: control character 0x00 is not allowed in YAML (a binary file?)");
  EXPECT_EQ(outcome("a: 1\nb: x\x7f"), "t.yaml:2:5: control character 0x7F is not allowed in YAML (a binary file?)");
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_3.yaml")).rfind("t.yaml:1:1: control character 0x00", 0), 0u)
      << outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_3.yaml"));
  EXPECT_EQ(outcome("a: 1\r\nb:\t2\r\n"), "(parsed)");
  // A ',' after a quoted scalar outside a flow collection: "''," looped too (3 bytes, the hour's
  // third finding, in fuzz/regressions).
  const std::string after_quote = ": ',' after a quoted value outside [ ] or { }";
  EXPECT_EQ(outcome("'',").rfind("t.yaml:1:3" + after_quote, 0), 0u) << outcome("'',");
  EXPECT_EQ(outcome("a: \"x\" , b").rfind("t.yaml:1:8" + after_quote, 0), 0u) << outcome("a: \"x\" , b");
  EXPECT_EQ(outcome("a: 'x\n  y', b").rfind("t.yaml:2:5" + after_quote, 0), 0u) << outcome("a: 'x\n  y', b");
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_4.yaml")).rfind("t.yaml:1:3" + after_quote, 0), 0u);
  // Any text after a quoted scalar but ':' or a comment: yaml-cpp loops on "'a' &b, c" and, on
  // the 14 bytes of the fifth finding (an anchor after a quoted scalar, in fuzz/regressions),
  // allocates until std::bad_alloc (2 GB in the fuzzer). It even reads "'a' &b" as two documents.
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_oom_5.yaml")),
            "t.yaml:1:7: '&' after a quoted value outside [ ] or { } (it ends its node: only ':' or a comment may follow)");
  EXPECT_EQ(outcome("'a' &b, c").rfind("t.yaml:1:5: '&' after a quoted value", 0), 0u) << outcome("'a' &b, c");
  EXPECT_EQ(outcome("- 'a' x").rfind("t.yaml:1:7: 'x' after a quoted value", 0), 0u) << outcome("- 'a' x");
  EXPECT_EQ(outcome("a: \"x\"#c").rfind("t.yaml:1:7: '#' after a quoted value", 0), 0u) << outcome("a: \"x\"#c");
  // A ',' where a node begins after its properties (a tag, an anchor) or a document marker:
  // yaml-cpp loops at the top level, allocating ("!,\xF0", the sixth finding, 3 bytes, in
  // fuzz/regressions); in a sequence or a map it refuses them itself, and so do we.
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_6.yaml")).rfind("t.yaml:1:2" + why, 0), 0u)
      << outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_6.yaml"));
  EXPECT_EQ(outcome("!t ,").rfind("t.yaml:1:4" + why, 0), 0u) << outcome("!t ,");
  EXPECT_EQ(outcome("&a,").rfind("t.yaml:1:3" + why, 0), 0u) << outcome("&a,");
  EXPECT_EQ(outcome("!!str &a , b").rfind("t.yaml:1:10" + why, 0), 0u) << outcome("!!str &a , b");
  EXPECT_EQ(outcome("!<tag:x,2002:y> ,").rfind("t.yaml:1:17" + why, 0), 0u) << outcome("!<tag:x,2002:y> ,");
  EXPECT_EQ(outcome("--- ,").rfind("t.yaml:1:5" + why, 0), 0u) << outcome("--- ,");
  EXPECT_EQ(outcome("--- &a ,").rfind("t.yaml:1:8" + why, 0), 0u) << outcome("--- &a ,");
  EXPECT_EQ(outcome("a: 1\n... ,").rfind("t.yaml:2:5" + why, 0), 0u) << outcome("a: 1\n... ,");
  EXPECT_EQ(outcome("- &a ,").rfind("t.yaml:1:6" + why, 0), 0u) << outcome("- &a ,");
  EXPECT_EQ(outcome("a: !t &x ,"), "t.yaml:1:10: YAML syntax error: end of map not found");  // yaml-cpp's own
  // Text after a flow collection, as after a quoted scalar: yaml-cpp loops on "[a]," (the ninth
  // finding, 58 bytes, and its reduction, in fuzz/regressions).
  const std::string after_flow = " after a [ ] or { } collection outside [ ] or { }";
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_9.yaml")).rfind("t.yaml:2:29: ','" + after_flow, 0), 0u)
      << outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_9.yaml"));
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_9_minimal.yaml")),
            "t.yaml:1:4: ','" + after_flow + " (a list written without its brackets?)");
  EXPECT_EQ(outcome("{a: 1} ,").rfind("t.yaml:1:8: ','" + after_flow, 0), 0u) << outcome("{a: 1} ,");
  EXPECT_EQ(outcome("[a] x"), "t.yaml:1:5: 'x'" + after_flow + " (it ends its node: only ':' or a comment may follow)");
  EXPECT_EQ(outcome("a: [1,\n  2], 3").rfind("t.yaml:2:5: ','" + after_flow, 0), 0u) << outcome("a: [1,\n  2], 3");
  // A bracket inside a plain scalar opens nothing either: `x[` is the plain `x[`, and a ',' on
  // the next line begins a value (the eighth finding, 330 bytes, in fuzz/regressions).
  const std::string stray = " (a stray comma? the list or map it belongs to is not open)";
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_8.yaml")), "t.yaml:20:1" + why + stray);
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_8_minimal.yaml")), "t.yaml:2:1" + why + stray);
  EXPECT_EQ(outcome("a: x{\n, b").rfind("t.yaml:2:1" + why, 0), 0u) << outcome("a: x{\n, b");
  // An explicit key ('? '), which no TECS file needs: yaml-cpp loops on a tagged or anchored
  // scalar document followed by one ("! o\n? ", reduced from the seventh finding's 230 bytes,
  // both in fuzz/regressions).
  const std::string explicit_key = ": explicit keys ('? ') are not used in TECS files (write 'key: value')";
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_7.yaml")), "t.yaml:9:1" + explicit_key);
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_7_minimal.yaml")), "t.yaml:2:1" + explicit_key);
  EXPECT_EQ(outcome("&a o\n? x"), "t.yaml:2:1" + explicit_key);
  EXPECT_EQ(outcome("? \"k\n  , j\"\n: v"), "t.yaml:1:1" + explicit_key);
  EXPECT_EQ(outcome("a:\n  - ? b\n    : c"), "t.yaml:2:5" + explicit_key);
  EXPECT_EQ(outcome("?"), "t.yaml:1:1" + explicit_key);
  EXPECT_EQ(outcome("a: ?b\nc: x?"), "(parsed)");  // a '?' inside a plain scalar is a character of it
  // A quote or bracket on a continuation line of a plain scalar opens nothing either: `[` begins
  // the third line of the root scalar "=C [\xC5r" and yaml-cpp loops on the ',' two lines down
  // (the tenth finding, 18 bytes, reduced to "C\n[\n#\n,", both in fuzz/regressions).
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_10.yaml")), "t.yaml:5:1" + why + stray);
  EXPECT_EQ(outcome(read_text_file(regressions / "scenario_yaml_cpp_hang_10_minimal.yaml")), "t.yaml:4:1" + why + stray);
  EXPECT_EQ(outcome("- a: hello\n   [x\n,"), "t.yaml:3:1" + why + stray);  // yaml-cpp loops on it too
  EXPECT_EQ(outcome("a: hello\n  'x\n, y'"), "t.yaml:3:1" + why + stray);
  EXPECT_EQ(outcome("--- hello\n{x\n,"), "t.yaml:3:1" + why + stray);
  // A comment ends a plain scalar (yaml-cpp agrees): the bracket after it opens a collection.
  EXPECT_EQ(outcome("a: b\n# c\n  [x\n, y]"), "t.yaml:3:3: YAML syntax error: end of map not found");
  EXPECT_EQ(outcome("a: b # c\n  [x\n, y]"), "t.yaml:2:3: YAML syntax error: end of map not found");
  // Through the scenario loader, as `tecs run` meets it.
  try {
    load_scenario((regressions / "scenario_yaml_cpp_hang.yaml").string());
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 1);
  }
}

TEST(YamlPrecheck, ValidCommasStillRead) {
  for (const char* yaml : {"a: [1\n, 2]",
                           "a: {x: 1\n  , y: 2}",
                           "a: |\n  , b\n",
                           "a: >-\n  , b\n  more\nc: 1",
                           "a: \"x\n  , y\"",
                           "a: 'it''s\n  , y'",
                           "a: x, y",
                           "# , a comment\na: 1",
                           "a: 1  # , b",
                           "- [a\n, b]",
                           "a: \"#\"\nb: [1\n, 2]",
                           "a: {\"k\":\"x\n, y\"}",
                           "- \"x\n  , y\"",
                           "'k': v",
                           "\"k\" : v",
                           "a: 'x' # c",
                           "a: 'x'  \t",
                           "a: ['x', \"y\"]",
                           "- 'x'\n- \"y\"",
                           "a: !t &x b, c",
                           "&x [a, b]",
                           "!t a, b",
                           "--- a, b",
                           "---\na: 1\n...\n",
                           "- &a x\n- *a",
                           "a: !!str 1, 2",
                           "!<tag:x,2002:y> v",
                           "[a]: b",
                           "[a] # c",
                           "a: [[1, 2], [3]]  # m",
                           "- {a: [1]}\n- [2]",
                           "&a [x\n, y]",
                           "a: &b [1\n, 2]",
                           "- !t {k: 1\n  , j: 2}",
                           "a: !t &c 'x\n  , y'"}) {
    EXPECT_EQ(outcome(yaml), "(parsed)") << yaml;
  }
}

// A plain scalar may go on over several lines (indented past its collection); brackets and
// quotes in it are text, and the collections after it still read.
TEST(YamlPrecheck, PlainScalarsOverSeveralLinesStillRead) {
  for (const char* yaml :
       {"description: runs the elevator\n  up [to] the 'middle'\nb: [1\n, 2]", "=C\n[x", "- hello\n [x\n- {a: 1\n  , b: 2}",
        "a:\n  hello\n  [x\nb: 1", "- a: hello\n   \"x\n  b: [1\n  , 2]", "a:\n  - b: c\n    [d]: e", "a: x\n\n  [y\nb: 'z'"}) {
    EXPECT_EQ(outcome(yaml), "(parsed)") << yaml;
  }
}

TEST(YamlPrecheck, EveryShippedYamlFileStillReads) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(tecs::testing::source_dir() / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_EQ(outcome(read_text_file(e.path())), "(parsed)") << e.path();
    ++files;
  }
  EXPECT_GE(files, 4u);
}

}  // namespace
}  // namespace tecs::core
