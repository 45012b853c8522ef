#include "cli/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace steadyturn::cli {
namespace {

constexpr int kBarWidth_chars = 40;
constexpr int kPercent = 100;

}  // namespace

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    if (enabled_ && shown_percent_ >= 0) std::fputs("\r\033[K", stderr);  // carriage return, erase line
}

void ProgressBar::update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return;
    const int percent = static_cast<int>(kPercent * done / total);
    if (percent == shown_percent_) return;
    shown_percent_ = percent;
    const int filled = kBarWidth_chars * percent / kPercent;
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth_chars - filled, ' ');
    std::fprintf(stderr, "\r%s [%s] %3d%%", label_.c_str(), bar.c_str(), percent);
    std::fflush(stderr);
}

}  // namespace steadyturn::cli
