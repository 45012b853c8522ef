#pragma once
// Rows produced on several threads and consumed in row order through a small
// reorder buffer: the shape of a streamed map (solver/map_solver.hpp), where
// each worker solves and formats a row and the rows must reach the file in
// grid order, whatever the thread count.
//
// Workers take the next unclaimed row (so rows in flight are consecutive-ish)
// and hand its bytes to the buffer. The buffer holds at most `window` rows
// that are finished but not yet consumed: a worker whose row is `window` or
// more rows ahead of the next one to consume waits (it cannot deadlock: the
// worker holding that next row is never made to wait). So at most
// window + threads rows exist at any moment, however many the grid has.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace steadyturn::solver {

// Row `row`'s bytes into `text` (given empty, with capacity left by earlier
// rows). Called from any worker, concurrently for different rows.
using RowProducer = std::function<void(std::size_t row, std::string& text)>;
// Rows in order 0, 1, 2, ...; one call at a time, from whichever worker
// completed the run.
using RowConsumer = std::function<void(std::size_t row, std::string_view text)>;

// Finished rows held per worker thread: two let a worker run one row ahead
// of a slow neighbour without waiting, and keep the bound small.
inline constexpr std::size_t kReorderRowsPerThread = 2;

// produce(i) for every i in [0, rows) on `threads` workers (1: the calling
// thread only), consume(i, text) in order. An exception of produce(i) is
// raised when row i's turn to be consumed comes (so it is the first in row
// order, the same for any thread count), one of consume at once; either
// stops the handing out of rows, wakes every waiting worker and is rethrown
// here once all workers have stopped. Rows after it are not consumed.
void for_rows_in_order(std::size_t rows, unsigned threads, const RowProducer& produce, const RowConsumer& consume);

}  // namespace steadyturn::solver
