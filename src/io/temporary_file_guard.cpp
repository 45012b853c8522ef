#include "io/temporary_file_guard.hpp"

#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <mutex>

namespace steadyturn::io {
namespace {

// Outputs are written one after another; a few slots leave room for a
// command that holds more than one open at a time.
constexpr int kSlots = 8;
constexpr std::array kSignals{SIGINT, SIGTERM, SIGHUP};

struct Slot {
    std::atomic<bool> taken{false};  // claimed by a guard
    std::atomic<bool> armed{false};  // `path` is complete and to be removed
    char path[PATH_MAX] = {};
};

std::array<Slot, kSlots> g_slots;
std::once_flag g_handlers_installed;

extern "C" void remove_temporaries_and_reraise(int signal_number) {
    for (Slot& s : g_slots) {
        if (s.armed.load(std::memory_order_acquire)) ::unlink(s.path);
    }
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    ::sigaction(signal_number, &default_action, nullptr);
    ::raise(signal_number);
}

void install_handlers() {
    for (const int signal_number : kSignals) {
        struct sigaction previous {};
        ::sigaction(signal_number, nullptr, &previous);
        if (previous.sa_handler == SIG_IGN) continue;
        struct sigaction action {};
        action.sa_handler = remove_temporaries_and_reraise;
        sigemptyset(&action.sa_mask);
        for (const int other : kSignals) sigaddset(&action.sa_mask, other);
        ::sigaction(signal_number, &action, nullptr);
    }
}

// kSignals blocked in this thread for its lifetime (the commands create
// their output before starting any worker thread).
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t held;
        sigemptyset(&held);
        for (const int signal_number : kSignals) sigaddset(&held, signal_number);
        ::pthread_sigmask(SIG_BLOCK, &held, &previous_);
    }
    ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t previous_;
};

}  // namespace

TemporaryFileGuard::TemporaryFileGuard(const std::function<std::string()>& create) {
    const SignalsHeld held;
    std::call_once(g_handlers_installed, install_handlers);
    path_ = create();
    const std::string& path = path_;
    if (path.size() >= PATH_MAX) return;
    for (int k = 0; k < kSlots; ++k) {
        bool expected = false;
        if (!g_slots[k].taken.compare_exchange_strong(expected, true)) continue;
        std::memcpy(g_slots[k].path, path.c_str(), path.size() + 1);
        g_slots[k].armed.store(true, std::memory_order_release);
        slot_ = k;
        return;
    }
}

TemporaryFileGuard::~TemporaryFileGuard() {
    if (slot_ < 0) return;
    g_slots[slot_].armed.store(false, std::memory_order_release);
    g_slots[slot_].taken.store(false, std::memory_order_release);
}

}  // namespace steadyturn::io
