// The strict YAML layer (io/yaml_reader.hpp) on text in memory: each rule and
// each message, independent of any particular parameter file.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "io/yaml_reader.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn::test {
namespace {

using io::Rule;
using io::StrictMap;

std::string error_of(const std::function<void()>& read) {
    try {
        read();
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

const char* const kText =
    "a: 1.5\n"            // 1
    "name: front\n"       // 2
    "nested:\n"           // 3
    "  b: -2\n"           // 4
    "  c: abc\n"          // 5
    "  q: '3'\n"          // 6
    "  empty:\n"          // 7
    "items:\n"            // 8
    "  - {x: 1}\n"        // 9
    "  - {x: 2, y: 3}\n";  // 10

TEST(YamlReader, ReadsNumbersTextMapsAndLists) {
    const StrictMap root = io::load_yaml_text(kText, "t.yaml");
    EXPECT_EQ(root.number("a", Rule::positive), 1.5);
    EXPECT_EQ(root.text("name"), "front");
    EXPECT_EQ(root.map("nested").number("b", Rule::finite), -2.0);
    EXPECT_EQ(root.number_or("absent", Rule::finite, 7.0), 7.0);
    EXPECT_TRUE(root.has("a"));
    EXPECT_FALSE(root.has("absent"));
    const std::vector<StrictMap> items = root.list_of_maps("items");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[1].number("y", Rule::finite), 3.0);
    EXPECT_EQ(items[1].path(), "items[1]");
}

TEST(YamlReader, MessagesNameFileLineKeyPathExpectationAndValue) {
    const StrictMap root = io::load_yaml_text(kText, "t.yaml");
    const StrictMap nested = root.map("nested");
    EXPECT_EQ(error_of([&] { nested.number("b", Rule::non_negative); }),
              "t.yaml:4: nested.b: expected a number >= 0, got -2");
    EXPECT_EQ(error_of([&] { nested.number("c", Rule::finite); }), "t.yaml:5: nested.c: expected a number, got 'abc'");
    EXPECT_EQ(error_of([&] { nested.number("q", Rule::finite); }),
              "t.yaml:6: nested.q: expected a number, got the quoted string '3'");
    EXPECT_EQ(error_of([&] { nested.number("empty", Rule::finite); }),
              "t.yaml:7: nested.empty: expected a number, got an empty value");
    EXPECT_EQ(error_of([&] { nested.number("d", Rule::closed_range(0, 1)); }),
              "t.yaml:4: missing key 'nested.d' (a number in [0, 1])");
    EXPECT_EQ(error_of([&] { root.map("a"); }), "t.yaml:1: a: expected a map, got '1.5'");
    EXPECT_EQ(error_of([&] { root.number("nested", Rule::finite); }), "t.yaml:3: nested: expected a number, got a map");
    EXPECT_EQ(error_of([&] { root.one_of("name", {"x", "y"}); }), "t.yaml:2: name: expected one of x, y, got 'front'");
    EXPECT_EQ(error_of([&] { throw root.map("nested").error_at("b", "custom"); }), "t.yaml:4: nested.b: custom");
}

TEST(YamlReader, UnknownKeysAreFoundInEveryNestedMap) {
    const StrictMap root = io::load_yaml_text(kText, "t.yaml");
    root.number("a", Rule::finite);
    root.text("name");
    const StrictMap nested = root.map("nested");
    nested.number("b", Rule::finite);
    nested.text("c");
    nested.text("q");
    // nested.empty was never read either.
    EXPECT_EQ(error_of([&] { root.reject_unknown_keys(); }), "t.yaml:7: unknown key 'nested.empty' (also 'items')");
    const std::vector<StrictMap> items = root.list_of_maps("items");
    items[0].number("x", Rule::finite);
    items[1].number("x", Rule::finite);
    // nested.empty and items[1].y are unread; the second is reported with it.
    EXPECT_EQ(error_of([&] { root.reject_unknown_keys(); }),
              "t.yaml:7: unknown key 'nested.empty' (also 'items[1].y')");
}

TEST(YamlReader, FileLevelErrors) {
    EXPECT_EQ(error_of([] { io::load_yaml_text("a: 1\na: 2\n", "d.yaml"); }), "d.yaml:2: duplicate key 'a'");
    EXPECT_EQ(error_of([] { io::load_yaml_text("", "e.yaml"); }), "e.yaml: empty file (expected a map of keys)");
    EXPECT_EQ(error_of([] { io::load_yaml_text("# only a comment\n", "e.yaml"); }),
              "e.yaml: empty file (expected a map of keys)");
    EXPECT_EQ(error_of([] { io::load_yaml_text("- 1\n- 2\n", "l.yaml"); }),
              "l.yaml:1: expected a map of keys at the top level, got a list");
    EXPECT_EQ(error_of([] { io::load_yaml_text("a: 1\n---\nb: 2\n", "m.yaml"); }),
              "m.yaml:3: more than one YAML document (expected one map)");
    EXPECT_EQ(error_of([] { io::load_yaml_text("a: 1\nb: [2\n", "s.yaml"); }).rfind("s.yaml:", 0), 0u);
    const TempDir dir;
    EXPECT_EQ(error_of([&] { io::load_yaml_file(dir.file("none.yaml")); }), dir.file("none.yaml") + ": no such file");
    EXPECT_EQ(error_of([&] { io::load_yaml_file(dir.path().string()); }),
              dir.path().string() + ": is a directory, not a file");
}

}  // namespace
}  // namespace steadyturn::test
