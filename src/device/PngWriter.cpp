#include "device/PngWriter.h"

#include <pthread.h>
#include <unistd.h>

#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "base/Messages.h"
#include "device/AtomicFile.h"
#include "device/Png.h"

namespace rglvtk {
namespace device {
namespace {

struct Job {
  std::unique_ptr<AtomicFile> file;
  std::vector<unsigned char> rgb;
  int width = 0;
  int height = 0;
  int compression = 1;
};

class Worker {
 public:
  explicit Worker(int owner) : owner_(owner) {}
  // Never destroyed with a job or thread of another process (see writer()).
  ~Worker() { stop(); }

  int owner() const { return owner_; }

  void submit(Job job) {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !busy_; });
    job_ = std::move(job);
    busy_ = true;
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
    work_.notify_one();
  }

  // Waits for the job in flight; returns (and clears) its failure.
  std::string wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !busy_; });
    std::string failure;
    failure.swap(failure_);
    return failure;
  }

  bool busy() {
    std::lock_guard<std::mutex> lock(mutex_);
    return busy_;
  }

  void stop() {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      idle_.wait(lock, [&] { return !busy_; });
      stopping_ = true;
    }
    work_.notify_one();
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = false;
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      work_.wait(lock, [&] { return busy_ || stopping_; });
      if (busy_) {
        Job job = std::move(job_);
        lock.unlock();
        std::string failure;
        try {
          writePng(*job.file, job.rgb, job.width, job.height, job.compression);
        } catch (const std::exception& e) {
          failure = e.what();
        } catch (...) {
          failure = "unknown error";
        }
        // Every failure names the file (std::bad_alloc says only that).
        const std::string& path = job.file->path();
        if (!failure.empty() && failure.find("'" + path + "'") == std::string::npos) {
          failure = "writing the snapshot to '" + path + "' (argument 'filename') failed: " + failure;
        }
        // Destroyed here, outside the lock: a failed write removes its
        // temporary file now.
        job = Job();
        lock.lock();
        // Keep the first failure: it is the one the user must hear of.
        if (!failure.empty() && failure_.empty()) failure_ = failure;
        busy_ = false;
        idle_.notify_all();
      } else if (stopping_) {
        return;
      }
    }
  }

  int owner_;
  std::mutex mutex_;
  std::condition_variable work_;
  std::condition_variable idle_;
  Job job_;
  bool busy_ = false;
  bool stopping_ = false;
  std::string failure_;
  std::thread thread_;
};

Worker* theWorker = nullptr;
// Off unless a call asks (rgl.snapshot(background = TRUE)): a file is complete
// when its writer returns.
bool backgroundWrites = false;

// Before fork: the frame in flight is put in place first, so a child sees
// the file, and the worker's mutex is not held while the process is copied.
void beforeFork() {
  Worker* w = theWorker;
  if (w != nullptr && w->owner() == static_cast<int>(getpid())) {
    // The failure stays for the parent's next flush point.
    std::string failure = w->wait();
    if (!failure.empty()) pushMessage(failure);
  }
}

// The process that loaded the library. A forked child (mclapply) ends
// without finalisers, so a frame left in flight there would be lost: it
// writes synchronously, even when the parent never wrote in the background.
const int loadedIn = static_cast<int>(getpid());

bool inOwnProcess() {
  const int self = static_cast<int>(getpid());
  return self == loadedIn && (theWorker == nullptr || theWorker->owner() == self);
}

// At exit (R's finaliser normally came first): the frame in flight is put
// in place, and the thread is joined before the library goes away.
struct JoinAtExit {
  ~JoinAtExit() { PngWriter::shutdown(); }
} joinAtExit;

Worker& worker() {
  if (theWorker == nullptr) {
    pthread_atfork(&beforeFork, nullptr, nullptr);
    theWorker = new Worker(static_cast<int>(getpid()));
  }
  return *theWorker;
}

std::string earlierFailure(const std::string& failure) {
  return "an earlier snapshot, written in the background, failed: " + failure;
}

}  // namespace

void PngWriter::write(const std::string& path, std::vector<unsigned char>&& rgbBottomUp,
                      int width, int height, int compression) {
  const bool background = backgroundWrites;
  // The same name's earlier frame is in place before this one starts, and
  // what it failed with stops the loop here, as a synchronous write would.
  flush();
  auto file = std::make_unique<AtomicFile>(path, "the snapshot", "filename");
  const bool direct =
      file->kind() == AtomicFile::Kind::Direct || file->kind() == AtomicFile::Kind::InPlace;
  if (!background || direct || !inOwnProcess()) {
    writePng(*file, rgbBottomUp, width, height, compression);
    return;
  }
  Job job;
  job.file = std::move(file);
  job.rgb = std::move(rgbBottomUp);
  job.width = width;
  job.height = height;
  job.compression = compression;
  worker().submit(std::move(job));
}

void PngWriter::setBackground(bool on) { backgroundWrites = on; }

bool PngWriter::background() { return backgroundWrites; }

void PngWriter::flush() {
  if (theWorker == nullptr || !inOwnProcess()) return;
  const std::string failure = theWorker->wait();
  if (!failure.empty()) throw std::runtime_error(earlierFailure(failure));
}

void PngWriter::flushWarning() {
  try {
    flush();
  } catch (const std::exception& e) {
    pushMessage(e.what());
  }
}

bool PngWriter::pending() { return theWorker != nullptr && inOwnProcess() && theWorker->busy(); }

void PngWriter::shutdown() {
  if (theWorker == nullptr || !inOwnProcess()) return;
  flushWarning();
  theWorker->stop();
}

}  // namespace device
}  // namespace rglvtk
