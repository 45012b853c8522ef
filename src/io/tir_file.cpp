#include "io/tir_file.hpp"
#include "io/plain_text.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "io/number_text.hpp"
#include "io/text_file.hpp"

namespace steadyturn::io {

namespace {

std::string upper(std::string_view text) {
    std::string out(text);
    for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return out;
}

// A comment starts with `$` or `!` outside quotes.
bool is_comment_start(char ch) { return ch == '$' || ch == '!'; }

// The value right of `=`: a quoted string, or the text up to a comment.
TirValue parse_value(std::string_view raw, const std::string& file, int line) {
    std::string_view v = trim_blanks(raw);
    TirValue out;
    out.line = line;
    if (!v.empty() && v.front() == '\'') {
        const std::size_t close = v.find('\'', 1);
        if (close == std::string_view::npos) throw InputError(file_line(file, line) + "unterminated quoted value");
        const std::string_view rest = trim_blanks(v.substr(close + 1));
        if (!rest.empty() && !is_comment_start(rest.front())) {
            throw InputError(file_line(file, line) + "unexpected text after the quoted value: '" + std::string(rest) +
                             "'");
        }
        out.text = std::string(v.substr(1, close - 1));
        out.quoted = true;
        return out;
    }
    std::size_t end = 0;
    while (end < v.size() && !is_comment_start(v[end])) ++end;
    out.text = std::string(trim_blanks(v.substr(0, end)));
    return out;
}

}  // namespace

TirFile::TirFile(std::string name, std::map<std::string, Section, std::less<>> sections)
    : file_(std::move(name)), sections_(std::move(sections)) {}

bool TirFile::has_section(std::string_view section) const { return sections_.find(section) != sections_.end(); }

const TirFile::Section* TirFile::section(std::string_view section) const {
    const auto it = sections_.find(section);
    return it == sections_.end() ? nullptr : &it->second;
}

const TirValue* TirFile::find(std::string_view section, std::string_view key) const {
    const Section* s = this->section(section);
    if (s == nullptr) return nullptr;
    const auto it = s->find(key);
    return it == s->end() ? nullptr : &it->second;
}

InputError TirFile::error_at(std::string_view section, std::string_view key, const std::string& what) const {
    const TirValue* v = find(section, key);
    const std::string where = v ? file_line(file_, v->line) : file_ + ": ";
    return InputError(where + "[" + std::string(section) + "] " + std::string(key) + ": " + what);
}

std::string TirFile::text(std::string_view section, std::string_view key, std::string_view why) const {
    const TirValue* v = find(section, key);
    if (v == nullptr) {
        throw InputError(file_ + ": missing key [" + std::string(section) + "] " + std::string(key) + " (" +
                         std::string(why) + ")");
    }
    return v->text;
}

double TirFile::number(std::string_view section, std::string_view key, std::string_view why) const {
    const std::string t = text(section, key, why);
    const std::optional<double> x = find(section, key)->quoted ? std::nullopt : parse_number(t);
    if (!x || !std::isfinite(*x)) throw error_at(section, key, "expected a finite number, got '" + t + "'");
    return *x;
}

std::optional<double> TirFile::number_if_present(std::string_view section, std::string_view key) const {
    if (find(section, key) == nullptr) return std::nullopt;
    return number(section, key, "");
}

TirFile parse_tir_text(const std::string& text, const std::string& name) {
    std::map<std::string, TirFile::Section, std::less<>> sections;
    std::istringstream in(text);
    std::string raw_line;
    int line = 0;
    TirFile::Section* current = nullptr;
    std::string current_name;
    bool in_table = false;
    while (std::getline(in, raw_line)) {
        ++line;
        if (!raw_line.empty() && raw_line.back() == '\r') raw_line.pop_back();  // CRLF
        const std::string_view l = trim_blanks(raw_line);
        if (l.empty() || is_comment_start(l.front())) continue;
        if (l.front() == '[') {
            const std::size_t close = l.find(']');
            if (close == std::string_view::npos) throw InputError(file_line(name, line) + "unterminated section header");
            current_name = upper(trim_blanks(l.substr(1, close - 1)));
            if (sections.count(current_name) != 0) {
                throw InputError(file_line(name, line) + "duplicate section [" + current_name + "]");
            }
            current = &sections[current_name];
            in_table = false;
            continue;
        }
        if (l.front() == '{') in_table = true;  // a table's column header, e.g. {radial width}
        if (in_table) continue;
        const std::size_t eq = l.find('=');
        if (eq == std::string_view::npos) {
            throw InputError(file_line(name, line) + "expected 'KEY = value' or a [SECTION] header, got '" +
                             std::string(l) + "'");
        }
        if (current == nullptr) throw InputError(file_line(name, line) + "a key before the first [SECTION] header");
        const std::string key = upper(trim_blanks(l.substr(0, eq)));
        if (key.empty()) throw InputError(file_line(name, line) + "a value without a key");
        if (current->count(key) != 0) {
            throw InputError(file_line(name, line) + "duplicate key [" + current_name + "] " + key + " (first on line " +
                             std::to_string(current->at(key).line) + ")");
        }
        (*current)[key] = parse_value(l.substr(eq + 1), name, line);
    }
    return TirFile(name, std::move(sections));
}

TirFile read_tir_file(const std::string& path) { return parse_tir_text(read_text_file(path), path); }

}  // namespace steadyturn::io
