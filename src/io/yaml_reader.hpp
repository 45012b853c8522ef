#pragma once
// Strict reading of YAML parameter files (STYLE.md, "Configuration and
// errors"): every key is read by name with the rule its value must satisfy;
// missing keys, unknown keys, duplicate keys and wrong types are errors, and
// every error is one line that names the file, the 1-based line, the key path,
// what was expected and what was found:
//
//   tyres/x.yaml:12: magic_formula.R0_m: expected a number > 0, got -0.06
//   tyres/x.yaml:9: missing key 'magic_formula.lateral.pKy6' (a finite number)
//   tyres/x.yaml:14: unknown key 'magic_formula.lateral.pKy8'
//   tyres/x.yaml:3: geometry.outer_radius_m: expected a number, got 'abc'
//
// A StrictMap is a handle on one YAML map; copies share what has been read.
// map() and list_of_maps() hand out handles on nested maps, and
// reject_unknown_keys() checks the map and, recursively, every nested map
// handed out so far. yaml-cpp stays behind this interface.

#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_error.hpp"
#include "io/number_rule.hpp"

namespace steadyturn::io {

class StrictMap {
public:
    struct State;  // defined in yaml_reader.cpp
    explicit StrictMap(std::shared_ptr<State> state);

    bool has(std::string_view key) const;

    // A number (plain YAML scalar) that satisfies `rule`; .nan and .inf never do.
    double number(std::string_view key, const Rule& rule) const;
    // As number(), or `fallback` when the key is absent.
    double number_or(std::string_view key, const Rule& rule, double fallback) const;

    // Any scalar, as written.
    std::string text(std::string_view key) const;
    std::string text_or(std::string_view key, const std::string& fallback) const;
    // A scalar that is one of `choices`.
    std::string one_of(std::string_view key, std::initializer_list<std::string_view> choices) const;

    // A nested map; asking twice for the same key gives the same map.
    StrictMap map(std::string_view key) const;
    // A list whose every item is a map; items are named KEY[i] in messages.
    std::vector<StrictMap> list_of_maps(std::string_view key) const;

    // Throws for the keys present but never read, here and in every nested map
    // handed out: `unknown key 'a.b'` (the others, if any, listed after it).
    void reject_unknown_keys() const;

    // For checks that involve more than one key (e.g. crown radius < outer
    // radius): an InputError located at `key`, "FILE:LINE: PATH.KEY: what".
    InputError error_at(std::string_view key, const std::string& what) const;
    // An InputError located at this map, "FILE:LINE: PATH: what".
    InputError error(const std::string& what) const;

    const std::string& file() const;
    // Dotted path of this map from the top of the file ("" at the top).
    const std::string& path() const;

private:
    std::shared_ptr<State> state_;
};

// Reads a file holding exactly one YAML document whose top level is a map.
// A missing or unreadable file, a YAML syntax error, an empty file or a
// top-level value that is not a map is an InputError naming the file (and,
// where there is one, the line).
StrictMap load_yaml_file(const std::string& path);

// The same from text in memory; `name` stands for the file name in messages.
StrictMap load_yaml_text(const std::string& text, const std::string& name);

}  // namespace steadyturn::io
