#include "solver/ordered_rows.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace steadyturn::solver {
namespace {

// The reorder buffer: `window` slots, row i in slot i % window. A slot is
// reused only after its row was consumed, because a row may enter only
// while it is less than `window` rows past the next one to consume.
class ReorderBuffer {
public:
    ReorderBuffer(std::size_t window, const RowConsumer& consume) : slots_(window), consume_(consume) {}

    // Hands row `row`'s bytes over (swapped for the slot's emptied buffer,
    // so capacities are reused), or the exception its production threw,
    // after waiting while the row is too far ahead. If it is the next row
    // to consume and no worker is consuming, this worker consumes every
    // ready row in order (the consumer runs without the lock, on the one
    // slot nobody else may touch then). A row's exception is raised when
    // its turn comes, so the error reported is the first in row order,
    // whatever the thread count.
    void put(std::size_t row, std::string& text, std::exception_ptr error) {
        std::unique_lock lock(mutex_);
        has_room_.wait(lock, [&] { return stopped_ || row < next_ + slots_.size(); });
        if (stopped_) return;
        Slot& slot = slots_[row % slots_.size()];
        slot.text.swap(text);
        slot.error = std::move(error);
        slot.full = true;
        if (consuming_ || row != next_) return;
        consuming_ = true;
        while (!stopped_ && slots_[next_ % slots_.size()].full) {
            Slot& ready = slots_[next_ % slots_.size()];
            if (ready.error) {
                stop_locked(ready.error);
                break;
            }
            const std::size_t consumed = next_;  // changed only by this consumer
            lock.unlock();
            try {
                consume_(consumed, ready.text);
            } catch (...) {
                lock.lock();
                stop_locked(std::current_exception());
                break;
            }
            lock.lock();
            ready.text.clear();
            ready.full = false;
            ++next_;
            has_room_.notify_all();
        }
        consuming_ = false;
    }

    // Records the first failure and releases every waiting worker.
    void stop(std::exception_ptr error) {
        const std::lock_guard lock(mutex_);
        stop_locked(std::move(error));
    }

    bool stopped() {
        const std::lock_guard lock(mutex_);
        return stopped_;
    }

    std::exception_ptr error() {
        const std::lock_guard lock(mutex_);
        return error_;
    }

private:
    struct Slot {
        std::string text;
        std::exception_ptr error;
        bool full = false;
    };

    void stop_locked(std::exception_ptr error) {
        if (!error_) error_ = std::move(error);
        stopped_ = true;
        has_room_.notify_all();
    }

    std::vector<Slot> slots_;
    const RowConsumer& consume_;
    std::mutex mutex_;
    std::condition_variable has_room_;
    std::size_t next_ = 0;  // the next row to consume
    bool consuming_ = false;
    bool stopped_ = false;
    std::exception_ptr error_;
};

}  // namespace

void for_rows_in_order(std::size_t rows, unsigned threads, const RowProducer& produce, const RowConsumer& consume) {
    if (rows == 0) return;
    threads = static_cast<unsigned>(std::clamp<std::size_t>(threads, 1, rows));
    ReorderBuffer buffer(kReorderRowsPerThread * threads, consume);
    std::atomic<std::size_t> next_row{0};
    auto work = [&] {
        std::string text;  // this worker's row buffer, traded with the slots'
        for (std::size_t i = next_row++; i < rows && !buffer.stopped(); i = next_row++) {
            text.clear();
            std::exception_ptr error;
            try {
                produce(i, text);
            } catch (...) {
                error = std::current_exception();
            }
            try {
                buffer.put(i, text, std::move(error));
            } catch (...) {  // e.g. std::bad_alloc taking the row over
                buffer.stop(std::current_exception());
            }
        }
    };
    if (threads == 1) {
        work();
    } else {
        std::vector<std::jthread> workers;
        workers.reserve(threads);
        for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
    }  // jthreads join here
    if (const std::exception_ptr error = buffer.error()) std::rethrow_exception(error);
}

}  // namespace steadyturn::solver
