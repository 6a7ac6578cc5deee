#include "batch/mpi_batch.h"

#include <mpi.h>

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "batch/progress.h"
#include "batch/results_writer.h"
#include "batch/run_store.h"

namespace leme::batch {

namespace {

enum Tag : int { kReady = 1, kResult = 2, kRun = 3, kStop = 4 };

// Indices still to run, shared by the dispatcher (for remote ranks) and rank 0's own worker.
class WorkQueue {
  public:
    void push(std::size_t index) {
        std::lock_guard lock(mutex_);
        pending_.push_back(index);
    }
    bool take(std::size_t& index) {
        std::lock_guard lock(mutex_);
        if (pending_.empty()) return false;
        index = pending_.front();
        pending_.pop_front();
        return true;
    }
    // Returns how many were dropped.
    std::size_t clear() {
        std::lock_guard lock(mutex_);
        return std::exchange(pending_, {}).size();
    }
    // Rank 0's worker hands its records back through here.
    void finished(RunRecord record) {
        {
            std::lock_guard lock(mutex_);
            done_.push_back(std::move(record));
        }
        wake_.notify_one();
    }
    std::deque<RunRecord> collect(std::chrono::milliseconds wait) {
        std::unique_lock lock(mutex_);
        wake_.wait_for(lock, wait, [&] { return !done_.empty(); });
        return std::exchange(done_, {});
    }

  private:
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::size_t> pending_;
    std::deque<RunRecord> done_;
};

void sendString(const std::string& text, int to, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receiveString(const MPI_Status& status) {
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string text(static_cast<std::size_t>(count), '\0');
    MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return text;
}

}  // namespace

int dispatchRuns(const Sweep& sweep, const RunExecutor& executor, const BatchOptions& options,
                 int ranks) {
    WorkQueue queue;
    std::string fatal;
    RunStore store(options.out, executor.layout().hash);
    const std::size_t total = sweep.runCount();
    {
        std::vector<std::string> warnings;
        if (Result r = store.open(total, warnings); !r) fatal = r.message;
        for (const auto& w : warnings) std::fprintf(stderr, "leme-batch: warning: %s\n", w.c_str());
    }
    std::size_t missing = 0;
    if (fatal.empty()) {
        for (std::size_t i = 0; i < total; ++i) {
            if (!store.has(i)) {
                queue.push(i);
                ++missing;
            }
        }
        std::fprintf(stderr, "leme-batch: %zu runs, %zu already in %s, %zu to run on %d %s\n",
                     total, store.stored(), options.out.c_str(), missing, ranks,
                     ranks == 1 ? "process" : "processes");
    }
    Progress progress(total, total - missing, options.quiet);

    // Rank 0's own worker: MPI stays on this thread.
    std::thread local([&] {
        std::size_t index = 0;
        while (queue.take(index)) queue.finished(executor.run(index));
    });
    // On every way out, an exception included: a joinable std::thread's destructor would
    // std::terminate before main's MPI_Abort could stop the other ranks and say why.
    struct StopLocalWorker {
        WorkQueue& queue;
        std::thread& worker;
        ~StopLocalWorker() {
            queue.clear();
            if (worker.joinable()) worker.join();
        }
    } stopLocalWorker{queue, local};
    std::size_t received = 0;
    int workers = ranks - 1;
    // The run each worker rank was handed, so a record is stored only under the index that
    // rank was given: a stray or repeated message never overwrites another run's record.
    std::vector<std::optional<std::size_t>> running(static_cast<std::size_t>(ranks));
    auto keep = [&](const RunRecord& record, const std::string* encoded, int from) {
        RunRecord decoded;
        Result r = Result::success();
        if (!encoded) {
            r = store.store(record);
        } else if (!running[static_cast<std::size_t>(from)]) {
            r = Result::failure("rank " + std::to_string(from) + " sent a record unasked");
        } else {
            r = store.storeEncoded(*encoded, *running[static_cast<std::size_t>(from)], decoded);
            running[static_cast<std::size_t>(from)].reset();
        }
        if (!r && fatal.empty()) {
            fatal = r.message;
            missing -= queue.clear();  // nothing more is handed out; runs under way finish
        }
        ++received;
        progress.runDone(encoded ? decoded.ok : record.ok);
    };
    while (received < missing || workers > 0) {
        bool busy = false;
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (flag) {
            busy = true;
            const std::string text = receiveString(status);
            if (status.MPI_TAG == kResult) keep({}, &text, status.MPI_SOURCE);
            std::size_t index = 0;
            if (queue.take(index)) {
                const std::uint64_t next = index;
                running[static_cast<std::size_t>(status.MPI_SOURCE)] = index;
                MPI_Send(&next, 1, MPI_UINT64_T, status.MPI_SOURCE, kRun, MPI_COMM_WORLD);
            } else {
                MPI_Send(nullptr, 0, MPI_CHAR, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
                --workers;
            }
        }
        // Sleep when nothing came in; rank 0's worker's records wake it at once.
        for (const RunRecord& r : queue.collect(std::chrono::milliseconds(busy ? 0 : 2))) {
            keep(r, nullptr, 0);
        }
        progress.maybePrint();
    }
    local.join();
    for (const RunRecord& r : queue.collect(std::chrono::milliseconds(0))) keep(r, nullptr, 0);
    if (!fatal.empty()) {
        std::fprintf(stderr, "leme-batch: %s\n", fatal.c_str());
        return 2;
    }
    progress.finish();

    std::vector<RunRecord> records;
    if (Result r = store.readAll(records); !r) {
        std::fprintf(stderr, "leme-batch: %s\n", r.message.c_str());
        return 2;
    }
    auto series = [&](std::size_t index, std::vector<std::vector<double>>& rows) {
        RunRecord whole;
        Result r = store.read(index, whole);
        rows = std::move(whole.series);
        return r;
    };
    if (Result r = writeResults(options.out, sweep, executor.layout(), records, series); !r) {
        std::fprintf(stderr, "leme-batch: %s\n", r.message.c_str());
        return 2;
    }
    // The first failures on the terminal; all of them are in the table.
    constexpr std::size_t kFailuresShown = 20;
    std::size_t failed = 0;
    for (const RunRecord& r : records) {
        if (r.ok) continue;
        if (++failed <= kFailuresShown) {
            std::fprintf(stderr, "leme-batch: run %zu failed: %s\n", r.index, r.error.c_str());
        }
    }
    if (failed > kFailuresShown) {
        std::fprintf(stderr,
                     "leme-batch: ... and %zu more failed runs (their errors: summary.csv)\n",
                     failed - kFailuresShown);
    }
    std::fprintf(
        stderr, "leme-batch: %zu runs, %zu ok, %zu failed; %s/results.h5 and %s/summary.csv\n",
        records.size(), records.size() - failed, failed, options.out.c_str(), options.out.c_str());
    return 0;  // failed runs are results: a job scheduler should not see the batch as failed
}

int serveRuns(const RunExecutor& executor, std::uint64_t sweepHash) {
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
    for (;;) {
        MPI_Status status;
        MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        if (status.MPI_TAG == kStop) {
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return 0;
        }
        std::uint64_t index = 0;
        MPI_Recv(&index, 1, MPI_UINT64_T, 0, kRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const RunRecord record = executor.run(static_cast<std::size_t>(index));
        sendString(encodeRunRecord(record, sweepHash), 0, kResult);
    }
}

}  // namespace leme::batch
