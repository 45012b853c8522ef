#pragma once
// A one-line progress bar on standard error, drawn only when standard error
// is a terminal (isatty): piped or redirected runs stay silent, so logs and
// tests see no control characters.

#include <cstddef>
#include <string>

namespace steadyturn::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();  // clears the line
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // Redraws when the shown percentage changes. Not thread-safe: callers
    // serialise (solver::MapOptions::on_row_done is called one at a time).
    void update(std::size_t done, std::size_t total);

private:
    std::string label_;
    bool enabled_;
    int shown_percent_ = -1;
};

}  // namespace steadyturn::cli
