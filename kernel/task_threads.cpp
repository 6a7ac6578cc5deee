#include "kernel/task_threads.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "kernel/model.h"

namespace leme {

namespace {
using Clock = std::chrono::steady_clock;
// Polling before a thread sleeps: within an instant long enough to catch the next part offered
// (about 50 us), between instants about 20 us.
constexpr int kSpins = 5000;
constexpr int kIdleSpins = 2000;

void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

std::int64_t nanosecondsSince(Clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
}
}  // namespace

TaskThreads::~TaskThreads() { stopWorkers(); }

void TaskThreads::stopWorkers() {
    if (workers_.empty()) return;
    stopping_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    signal();  // a worker still helping with the last instant sees the new generation
    for (std::thread& t : workers_) t.join();
    workers_.clear();
    stopping_.store(false, std::memory_order_release);
}

void TaskThreads::resize(std::size_t threads) {
    threads = std::max<std::size_t>(threads, 1);
    if (threads == size()) return;
    stopWorkers();
    lists_.assign(threads, {});
    dispatched_.assign(threads, 0);
    work_ = std::make_unique<std::atomic<std::uint64_t>[]>(threads);  // zero: no instant yet
    for (std::size_t k = 1; k < threads; ++k) {
        // The generation it was made at: an instant started before it runs is still its.
        workers_.emplace_back([this, k, made = generation_.load()] { workerLoop(k, made); });
    }
}

template <typename Done>
void TaskThreads::waitFor(Done done, bool help) {
    int spins = 0;
    while (!done()) {
        if (help && helpOnce()) {
            spins = 0;
            continue;
        }
        const std::uint32_t seen = changes_.load(std::memory_order_acquire);
        if (done()) return;
        if (++spins < kSpins) {
            relax();
            continue;
        }
        changes_.wait(seen, std::memory_order_acquire);
        spins = 0;
    }
}

void TaskThreads::workerLoop(std::size_t thread, std::uint64_t seen) {
    while (true) {
        for (int spin = 0; spin < kIdleSpins && generation_.load(std::memory_order_acquire) == seen;
             ++spin) {
            relax();
        }
        generation_.wait(seen, std::memory_order_acquire);
        seen = generation_.load(std::memory_order_acquire);
        if (stopping_.load(std::memory_order_acquire)) return;
        runThread(thread, seen);
    }
}

void TaskThreads::signal() {
    changes_.fetch_add(1, std::memory_order_acq_rel);
    changes_.notify_all();
}

bool TaskThreads::ready(std::size_t index) const {
    for (std::uint32_t j : (*waits_)[index]) {
        if (!done_[j].load(std::memory_order_acquire)) return false;
    }
    return true;
}

std::size_t TaskThreads::run(const std::vector<Task*>& tasks,
                             const std::vector<std::vector<std::uint32_t>>& waits,
                             std::vector<std::int64_t>& busyNs) {
    const std::size_t n = tasks.size();
    const std::size_t threads = size();
    if (doneCapacity_ < n) {
        done_ = std::make_unique<std::atomic<bool>[]>(n);
        doneCapacity_ = n;
    }
    for (std::size_t i = 0; i < n; ++i) done_[i].store(false, std::memory_order_relaxed);
    if (errors_.size() < n) errors_.resize(n);
    for (auto& list : lists_) list.clear();
    for (std::size_t i = 0; i < n; ++i) {
        // A thread beyond the pool (never, as assign grows it) falls back to thread 0.
        const std::size_t k = tasks[i]->thread < threads ? tasks[i]->thread : 0;
        lists_[k].push_back(static_cast<std::uint32_t>(i));
    }
    std::fill(dispatched_.begin(), dispatched_.end(), 0);
    busyNs.resize(threads, 0);
    tasks_ = &tasks;
    waits_ = &waits;
    busy_ = &busyNs;
    tasksLeft_.store(n, std::memory_order_release);
    // Only this thread moves the generation between instants.
    const std::uint64_t generation = generation_.load(std::memory_order_relaxed) + 1;
    for (std::size_t k = 1; k < threads; ++k) {
        if (!lists_[k].empty()) work_[k].store(generation, std::memory_order_relaxed);
    }
    generation_.store(generation, std::memory_order_release);  // publishes the above
    generation_.notify_all();
    signal();  // and wakes a worker still helping with the last instant
    runThread(0, generation);
    // Every task done: their parts are finished (runParts waits for them) and what the workers
    // wrote for this instant (dispatched_, busy_, errors_) was written before their tasks' ends.
    std::size_t count = 0;
    for (std::size_t d : dispatched_) count += d;
    for (std::size_t i = 0; i < n; ++i) {
        if (!errors_[i].empty()) {
            std::string message = std::move(errors_[i]);
            for (std::size_t j = i; j < n; ++j) errors_[j].clear();
            throw TaskFailure(message, count);
        }
    }
    return count;
}

void TaskThreads::runThread(std::size_t thread, std::uint64_t generation) {
    if (thread == 0 || work_[thread].load(std::memory_order_relaxed) == generation) {
        for (std::uint32_t index : lists_[thread]) {
            waitFor([&] { return ready(index); }, true);
            runTask(index, thread);
        }
    }
    // Done with its own: help the others' parts until the instant is over (or, for a worker
    // that woke late, until the next one has begun).
    waitFor(
        [&] {
            return tasksLeft_.load(std::memory_order_acquire) == 0 ||
                   generation_.load(std::memory_order_acquire) != generation;
        },
        true);
}

void TaskThreads::runTask(std::size_t index, std::size_t thread) {
    Task& task = *(*tasks_)[index];
    const Clock::time_point started = Clock::now();
    for (EntryPoint* ep : task.entryPoints) {
        try {
            runEntryPoint(*ep, this);
        } catch (const std::exception& e) {
            errors_[index] = ep->path + ": " + e.what();
            break;
        }
        ++dispatched_[thread];
    }
    const std::int64_t elapsed = nanosecondsSince(started);
    task.timing.record(elapsed);
    (*busy_)[thread] += elapsed;
    done_[index].store(true, std::memory_order_release);
    tasksLeft_.fetch_sub(1, std::memory_order_acq_rel);
    signal();
}

void TaskThreads::runEntryPoint(EntryPoint& ep, TaskThreads* helpers) {
    if (ep.inputsLock && helpers) {
        std::lock_guard lock(*ep.inputsLock);
        ep.owner->prepareInputs();
    } else {
        ep.owner->prepareInputs();
    }
    ep.body();
    if (ep.hasParts()) {
        if (helpers && helpers->size() > 1) {
            helpers->runParts(ep);
        } else {
            const std::size_t count = ep.parts();
            for (std::size_t i = 0; i < count; ++i) ep.part(i);
        }
        ep.finish();
    }
    ++ep.runs;
}

void TaskThreads::runParts(EntryPoint& ep) {
    Offer offer;
    offer.entryPoint = &ep;
    offer.count = ep.parts();
    {
        std::lock_guard lock(offersMutex_);
        offers_.push_back(&offer);
        openOffers_.store(offers_.size(), std::memory_order_release);
    }
    signal();
    while (true) {
        std::size_t part;
        {
            std::lock_guard lock(offersMutex_);
            part = offer.next < offer.count ? offer.next++ : offer.count;
            if (part == offer.count) {  // no helper can take it now
                std::erase(offers_, &offer);
                openOffers_.store(offers_.size(), std::memory_order_release);
            }
        }
        if (part == offer.count) break;
        runPart(offer, part);
    }
    waitFor([&] { return offer.finished.load(std::memory_order_acquire) == offer.count; }, false);
    if (offer.errorPart != SIZE_MAX) throw std::runtime_error(offer.error);
}

bool TaskThreads::helpOnce() {
    if (openOffers_.load(std::memory_order_acquire) == 0) return false;
    Offer* offer = nullptr;
    std::size_t part = 0;
    {
        std::lock_guard lock(offersMutex_);
        for (Offer* o : offers_) {
            if (o->next < o->count) {
                offer = o;
                part = o->next++;
                break;
            }
        }
    }
    if (!offer) return false;
    runPart(*offer, part);
    return true;
}

void TaskThreads::runPart(Offer& offer, std::size_t part) {
    try {
        offer.entryPoint->part(part);
    } catch (const std::exception& e) {
        std::lock_guard lock(offer.errorMutex);
        if (part < offer.errorPart) {  // the first part's failure, whoever ran it
            offer.errorPart = part;
            offer.error = e.what();
        }
    }
    // The last touch of the offer: its owner may return as soon as it sees the count.
    offer.finished.fetch_add(1, std::memory_order_acq_rel);
    signal();
}

}  // namespace leme
