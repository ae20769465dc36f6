#pragma once
// Subscriptions whose handlers see only well-formed messages of the run they
// want.  Every buffer is checked before anything is allocated
// (safe_decode.hpp); a bad one is dropped and reported through `report`
// (at most once a second per channel, see WarningLimiter), and so is an
// exception from a handler: handlers run inside liblcm's C dispatch, which
// an exception must not cross.  Each subscription may filter by run id
// (run_id.hpp), read before decoding.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hallux/run_id.hpp"
#include "hallux/safe_decode.hpp"
#include "hallux/warning_limiter.hpp"

namespace hallux {

class Inbox {
 public:
  // Receives "CHANNEL: problem (message dropped)" texts, already rate-limited.
  using Report = std::function<void(const std::string& text)>;
  // True when a message of this run id is for this process.
  using RunFilter = std::function<bool(int64_t run_id)>;

  Inbox(lcm::LCM& lcm, Report report) : lcm_(lcm), report_(std::move(report)) {}
  ~Inbox() {
    for (auto& e : entries_) lcm_.unsubscribe(e->subscription);
  }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&)> handler, RunFilter accept = {}) {
    auto entry = std::make_unique<Typed<Msg>>();
    entry->handler = std::move(handler);
    add(channel, std::move(entry), std::move(accept));
  }
  // Only the run filter, no decoding (e.g. to notice another plant's ROBOT_STATE).
  void watch(const std::string& channel, RunFilter accept) {
    add(channel, std::make_unique<Entry>(), std::move(accept));
  }

  // Messages dropped as malformed or because their handler failed.
  long long dropped() const { return limiter_.total(); }

 private:
  struct Entry {
    virtual ~Entry() = default;
    void on(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      try {
        int64_t run_id = 0;
        if (!peek_run_id(rbuf->data, rbuf->data_size, run_id)) {
          inbox->reject(channel, std::to_string(rbuf->data_size) + " bytes, too short for a hallux message");
          return;
        }
        if (accept && !accept(run_id)) return;
        deliver(rbuf, channel);
      } catch (...) {  // e.g. out of memory while reporting: nothing may reach liblcm
      }
    }
    virtual void deliver(const lcm::ReceiveBuffer*, const std::string&) {}
    Inbox* inbox = nullptr;
    RunFilter accept;
    lcm::Subscription* subscription = nullptr;
  };
  template <class Msg>
  struct Typed : Entry {
    void deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel) override {
      // Decoded into the same message each time: every field is overwritten,
      // and its strings and arrays keep their storage from one message to the next.
      Msg& msg = msg_;
      const std::string error = safe_decode(rbuf->data, static_cast<size_t>(rbuf->data_size), msg);
      if (!error.empty()) {
        this->inbox->reject(channel, std::string(Msg::getTypeName()) + " " + error);
        return;
      }
      try {
        handler(msg);
      } catch (const std::exception& e) {
        this->inbox->reject(channel, std::string("handling it failed: ") + e.what());
      } catch (...) {
        this->inbox->reject(channel, "handling it failed");
      }
    }
    std::function<void(const Msg&)> handler;
    Msg msg_;
  };

  void add(const std::string& channel, std::unique_ptr<Entry> entry, RunFilter accept) {
    entry->inbox = this;
    entry->accept = std::move(accept);
    entry->subscription = lcm_.subscribe(channel, &Entry::on, entry.get());
    entries_.push_back(std::move(entry));
  }
  void reject(const std::string& channel, const std::string& problem) {
    const std::string text = limiter_.note(channel, channel + ": " + problem + " (message dropped)");
    if (!text.empty() && report_) report_(text);
  }

  lcm::LCM& lcm_;
  Report report_;
  WarningLimiter limiter_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace hallux
