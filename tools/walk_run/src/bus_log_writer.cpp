#include "hallux/walk/bus_log_writer.hpp"

#include <chrono>
#include <stdexcept>

namespace hallux::walk {

BusLogWriter::BusLogWriter(lcm::LCM& lcm, const std::string& path, std::function<int64_t()> utime)
    : lcm_(lcm), file_(std::make_unique<lcm::LogFile>(path, "w")), utime_(std::move(utime)) {
  if (!file_->good()) throw std::runtime_error("cannot write the LCM log '" + path + "': check the directory");
  sub_ = lcm_.subscribe(".*", &BusLogWriter::on_message, this);
}

BusLogWriter::~BusLogWriter() { lcm_.unsubscribe(sub_); }

void BusLogWriter::on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  const auto t0 = std::chrono::steady_clock::now();
  lcm::LogEvent event;
  event.eventnum = events_;
  event.timestamp = utime_();
  event.channel = channel;
  event.datalen = static_cast<int32_t>(buffer->data_size);
  event.data = buffer->data;
  file_->writeEvent(&event);
  ++events_;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace hallux::walk
