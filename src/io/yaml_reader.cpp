#include "io/yaml_reader.hpp"
#include "io/plain_text.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <unordered_map>

#include "io/number_text.hpp"
#include "io/quoted_text.hpp"
#include "io/text_file.hpp"
#include "io/utf8.hpp"

namespace steadyturn::io {

// Not in the anonymous namespace: StrictMap::State, a named class, holds
// entries (GCC warns of a named class with a member of internal linkage when
// this file is part of a unity build).
namespace strict_map_detail {

struct Entry {
    std::string key;
    int key_line = 0;
    YAML::Node value;
    bool used = false;
    std::shared_ptr<StrictMap::State> map;                 // set once read as a map
    std::vector<std::shared_ptr<StrictMap::State>> items;  // set once read as a list of maps
};

}  // namespace strict_map_detail

using strict_map_detail::Entry;

namespace {

// An unknown-key message names the first key and at most this many others
// (a file of 300 000 stray keys must not give a 5 MB line).
constexpr std::size_t kMaxListedUnknownKeys = 10;

std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// yaml-cpp marks are 0-based; a node without a position has line -1.
int line_of(const YAML::Node& node, int fallback) {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : fallback;
}

// What a value is, for "got ..." in messages.
std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map: return "a map";
        case YAML::NodeType::Sequence: return "a list";
        case YAML::NodeType::Scalar: return in_quotes(node.Scalar());
        default: return "an empty value";
    }
}

}  // namespace

struct StrictMap::State {
    std::shared_ptr<const std::string> file;
    std::string path;
    int line = 0;                // of the map's first key (of `{` for a flow map)
    std::vector<Entry> entries;  // in file order
    // Key → index into `entries`: each lookup is O(1), so reading a map of
    // n keys is O(n), not O(n²) (a linear search per key and per duplicate
    // test made 40 000 keys take 1.7 s).
    std::unordered_map<std::string_view, std::size_t> index;

    State(const YAML::Node& node, std::shared_ptr<const std::string> file_name, std::string map_path, int map_line)
        : file(std::move(file_name)), path(std::move(map_path)), line(map_line) {
        for (const auto& pair : node) {
            const int key_line = line_of(pair.first, line);
            if (!pair.first.IsScalar()) {
                throw InputError(file_line(*file, key_line) + (path.empty() ? "" : path + ": ") +
                                 "a key must be a plain name, got " + describe(pair.first));
            }
            Entry entry;
            entry.key = pair.first.Scalar();
            entry.key_line = key_line;
            entry.value = pair.second;
            entries.push_back(std::move(entry));
        }
        // Keys are viewed in place, so the index is built once `entries` no
        // longer moves.
        index.reserve(entries.size());
        for (std::size_t k = 0; k < entries.size(); ++k) {
            if (!index.emplace(entries[k].key, k).second) {
                throw InputError(file_line(*file, entries[k].key_line) + "duplicate key " +
                                 in_quotes(join(path, entries[k].key)));
            }
        }
    }

    State(const State&) = delete;  // `index` views the keys of `entries`
    State& operator=(const State&) = delete;

    Entry* find(std::string_view key) {
        const auto it = index.find(key);
        return it == index.end() ? nullptr : &entries[it->second];
    }

    // Errors about a value point at its key: the value may be empty (yaml-cpp
    // then marks the next line) or a block that starts on a later line.
    InputError error_at(const Entry& e, const std::string& what) const {
        return InputError(file_line(*file, e.key_line) + join(path, e.key) + ": " + what);
    }

    // The entry for `key`, marked as read; `expected` describes it if missing.
    Entry& require(std::string_view key, const std::string& expected) {
        Entry* e = find(key);
        if (e == nullptr) {
            throw InputError(file_line(*file, line) + "missing key '" + join(path, key) + "' (" + expected + ")");
        }
        e->used = true;
        return *e;
    }

    const std::string& scalar(Entry& e, const std::string& expected) const {
        if (!e.value.IsScalar()) throw error_at(e, "expected " + expected + ", got " + describe(e.value));
        return e.value.Scalar();
    }

    void collect_unknown(std::vector<std::pair<int, std::string>>& out) const {
        for (const Entry& e : entries) {
            if (!e.used) out.emplace_back(e.key_line, join(path, e.key));
            if (e.map) e.map->collect_unknown(out);
            for (const auto& item : e.items) item->collect_unknown(out);
        }
    }
};

StrictMap::StrictMap(std::shared_ptr<State> state) : state_(std::move(state)) {}

bool StrictMap::has(std::string_view key) const { return state_->find(key) != nullptr; }

double StrictMap::number(std::string_view key, const Rule& rule) const {
    Entry& e = state_->require(key, rule.description());
    const std::string& text = state_->scalar(e, "a number");
    // A quoted scalar is a string in YAML, even when it looks like a number.
    if (e.value.Tag() == "!") throw state_->error_at(e, "expected a number, got the quoted string " + in_quotes(text));
    const std::optional<double> value = parse_number(text);
    if (!value) throw state_->error_at(e, "expected a number, got " + in_quotes(text));
    if (!rule.accepts(*value)) throw state_->error_at(e, rule.violation(excerpt(text)));
    return *value;
}

double StrictMap::number_or(std::string_view key, const Rule& rule, double fallback) const {
    return has(key) ? number(key, rule) : fallback;
}

std::string StrictMap::text(std::string_view key) const {
    Entry& e = state_->require(key, "a string");
    return state_->scalar(e, "a string");
}

std::string StrictMap::text_or(std::string_view key, const std::string& fallback) const {
    return has(key) ? text(key) : fallback;
}

std::string StrictMap::one_of(std::string_view key, std::initializer_list<std::string_view> choices) const {
    std::string listed;
    for (std::string_view c : choices) listed += (listed.empty() ? "" : ", ") + std::string(c);
    Entry& e = state_->require(key, "one of " + listed);
    const std::string& value = state_->scalar(e, "one of " + listed);
    for (std::string_view c : choices) {
        if (value == c) return value;
    }
    throw state_->error_at(e, "expected one of " + listed + ", got " + in_quotes(value));
}

StrictMap StrictMap::map(std::string_view key) const {
    Entry& e = state_->require(key, "a map");
    if (!e.map) {
        if (!e.value.IsMap()) throw state_->error_at(e, "expected a map, got " + describe(e.value));
        e.map = std::make_shared<State>(e.value, state_->file, join(state_->path, key), line_of(e.value, e.key_line));
    }
    return StrictMap(e.map);
}

std::vector<StrictMap> StrictMap::list_of_maps(std::string_view key) const {
    Entry& e = state_->require(key, "a list of maps");
    if (e.items.empty()) {
        if (!e.value.IsSequence()) throw state_->error_at(e, "expected a list of maps, got " + describe(e.value));
        for (std::size_t i = 0; i < e.value.size(); ++i) {
            const YAML::Node item = e.value[i];
            const std::string item_path = join(state_->path, key) + "[" + std::to_string(i) + "]";
            const int item_line = line_of(item, e.key_line);
            if (!item.IsMap()) {
                throw InputError(file_line(*state_->file, item_line) + item_path + ": expected a map, got " +
                                 describe(item));
            }
            e.items.push_back(std::make_shared<State>(item, state_->file, item_path, item_line));
        }
    }
    std::vector<StrictMap> maps;
    for (const auto& item : e.items) maps.emplace_back(item);
    return maps;
}

void StrictMap::reject_unknown_keys() const {
    std::vector<std::pair<int, std::string>> unknown;  // (line, key path)
    state_->collect_unknown(unknown);
    if (unknown.empty()) return;
    std::string message = file_line(*state_->file, unknown.front().first) + "unknown key " + in_quotes(unknown.front().second);
    if (unknown.size() > 1) {
        message += " (also";
        const std::size_t listed = std::min(unknown.size(), kMaxListedUnknownKeys + 1);
        for (std::size_t i = 1; i < listed; ++i) message += (i > 1 ? ", " : " ") + in_quotes(unknown[i].second);
        if (listed < unknown.size()) message += " and " + std::to_string(unknown.size() - listed) + " more";
        message += ")";
    }
    throw InputError(message);
}

InputError StrictMap::error_at(std::string_view key, const std::string& what) const {
    if (const Entry* e = state_->find(key)) return state_->error_at(*e, what);
    return InputError(file_line(*state_->file, state_->line) + join(state_->path, key) + ": " + what);
}

InputError StrictMap::error(const std::string& what) const {
    return InputError(file_line(*state_->file, state_->line) + (state_->path.empty() ? "" : state_->path + ": ") +
                      what);
}

const std::string& StrictMap::file() const { return *state_->file; }

const std::string& StrictMap::path() const { return state_->path; }

StrictMap load_yaml_text(const std::string& text, const std::string& name) {
    // YAML 1.2 streams are Unicode; yaml-cpp reads UTF-8 and would pass
    // other bytes on into keys and values unchecked.
    if (const std::size_t bad = first_invalid_utf8(text); bad != std::string::npos) {
        const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n'));
        throw InputError(file_line(name, static_cast<int>(line)) + "not UTF-8 text: byte " +
                         excerpt(text.substr(bad, 1)) + " at offset " + std::to_string(bad) +
                         " (parameter files are UTF-8)");
    }
    std::vector<YAML::Node> documents;
    try {
        documents = YAML::LoadAll(text);
    } catch (const YAML::Exception& e) {
        throw InputError(file_line(name, e.mark.line + 1) + "YAML syntax error: " + e.msg);
    }
    if (documents.empty() || documents.front().IsNull()) {
        throw InputError(name + ": empty file (expected a map of keys)");
    }
    if (documents.size() > 1) {
        throw InputError(file_line(name, line_of(documents[1], 1)) + "more than one YAML document (expected one map)");
    }
    const YAML::Node& root = documents.front();
    if (!root.IsMap()) {
        throw InputError(file_line(name, line_of(root, 1)) + "expected a map of keys at the top level, got " +
                         describe(root));
    }
    constexpr int kFirstLine = 1;
    return StrictMap(std::make_shared<StrictMap::State>(root, std::make_shared<const std::string>(name), "",
                                                        line_of(root, kFirstLine)));
}

StrictMap load_yaml_file(const std::string& path) { return load_yaml_text(read_text_file(path), path); }

}  // namespace steadyturn::io
