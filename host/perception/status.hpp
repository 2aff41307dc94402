#pragma once
// Error as a return value (Zephyr style): ok, or a message that names what was wrong.
#include <string>
#include <utility>

namespace hri::perception {

class Status {
 public:
  static Status success() { return Status(); }
  static Status failure(std::string message) {
    Status s;
    s.message_ = message.empty() ? std::string("unspecified error") : std::move(message);
    return s;
  }
  bool ok() const { return message_.empty(); }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

}  // namespace hri::perception
