// The reorder buffer of streamed maps (solver/ordered_rows.hpp): rows reach
// the consumer in order for any thread count, the rows held at once stay
// within window + threads however many rows there are, and the error
// reported is the first in row order, whatever thread raised it first.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "solver/ordered_rows.hpp"

namespace steadyturn {
namespace {

using solver::for_rows_in_order;

// Rows of uneven cost (every 7th row slow), so workers overtake each other.
void uneven_work(std::size_t row) {
    if (row % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
}

TEST(OrderedRows, ConsumesEveryRowOnceInOrderForAnyThreadCount) {
    constexpr std::size_t kRows = 500;
    for (const unsigned threads : {1u, 2u, 3u, 8u}) {
        std::vector<std::size_t> seen;
        for_rows_in_order(
            kRows, threads,
            [](std::size_t row, std::string& text) {
                uneven_work(row);
                text = "row " + std::to_string(row);
            },
            [&](std::size_t row, std::string_view text) {
                EXPECT_EQ(text, "row " + std::to_string(row));
                seen.push_back(row);
            });
        ASSERT_EQ(seen.size(), kRows) << threads << " threads";
        for (std::size_t k = 0; k < kRows; ++k) ASSERT_EQ(seen[k], k) << threads << " threads";
    }
}

// Row 0 is slow: without the window every other row would finish and wait
// for it. Rows produced but not consumed never exceed window + threads.
TEST(OrderedRows, HoldsAtMostWindowPlusThreadsRows) {
    constexpr std::size_t kRows = 200;
    constexpr unsigned kThreads = 4;
    std::atomic<std::size_t> produced{0}, consumed{0}, most_held{0};
    for_rows_in_order(
        kRows, kThreads,
        [&](std::size_t row, std::string& text) {
            if (row == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
            text.assign(1, 'x');  // not = "x": GCC 12 warns falsely (-Wstringop-overflow) on that
            const std::size_t held = ++produced - consumed;
            std::size_t most = most_held;
            while (held > most && !most_held.compare_exchange_weak(most, held)) {
            }
        },
        [&](std::size_t, std::string_view) { ++consumed; });
    EXPECT_EQ(consumed, kRows);
    EXPECT_LE(most_held, solver::kReorderRowsPerThread * kThreads + kThreads);
    EXPECT_GE(most_held, 2u);  // the workers did run ahead of the slow row
}

// Rows 5 and 9 fail; 9 fails at once, 5 only after a delay, so on several
// threads 9's exception is thrown first (9 is within the window of 5 for
// two threads and more: it is produced before its worker waits). The one
// reported is row 5's, and rows from 5 on are not consumed.
TEST(OrderedRows, ReportsTheFirstErrorInRowOrder) {
    for (const unsigned threads : {1u, 2u, 4u}) {
        std::size_t consumed = 0;
        try {
            for_rows_in_order(
                100, threads,
                [](std::size_t row, std::string& text) {
                    if (row == 5) {
                        std::this_thread::sleep_for(std::chrono::milliseconds(20));
                        throw std::runtime_error("row 5");
                    }
                    if (row == 9) throw std::runtime_error("row 9");
                    text = "ok";
                },
                [&](std::size_t row, std::string_view) {
                    EXPECT_LT(row, 5u);
                    ++consumed;
                });
            ADD_FAILURE() << "no exception on " << threads << " threads";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "row 5") << threads << " threads";
        }
        EXPECT_EQ(consumed, 5u) << threads << " threads";
    }
}

TEST(OrderedRows, AConsumerErrorStopsTheRun) {
    std::size_t produced = 0;
    EXPECT_THROW(for_rows_in_order(
                     1000, 1, [&](std::size_t, std::string&) { ++produced; },
                     [](std::size_t row, std::string_view) {
                         if (row == 3) throw std::runtime_error("disk full");
                     }),
                 std::runtime_error);
    EXPECT_EQ(produced, 4u);  // one thread: nothing is produced after the failed row
}

TEST(OrderedRows, NoRowsIsNoCall) {
    bool called = false;
    for_rows_in_order(
        0, 4, [&](std::size_t, std::string&) { called = true; }, [&](std::size_t, std::string_view) { called = true; });
    EXPECT_FALSE(called);
}

}  // namespace
}  // namespace steadyturn
