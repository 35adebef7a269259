#ifndef RIDGELINE_TESTS_SERVER_AWAIT_EVENT_H_
#define RIDGELINE_TESTS_SERVER_AWAIT_EVENT_H_

#include <chrono>
#include <future>

#include "absl/synchronization/notification.h"
#include "absl/time/time.h"

namespace ridgeline {

// Waits until `event` is notified or `call` (the asynchronous call that
// should notify it) has ended, whichever comes first, however long that
// takes on a loaded machine: no clock decides the outcome. True if the event
// came; false means the call ended without it, and its result says why.
template <typename T>
bool AwaitEventOrEnd(absl::Notification& event, std::future<T>& call) {
  while (!event.WaitForNotificationWithTimeout(absl::Milliseconds(20))) {
    if (call.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      return event.HasBeenNotified();
    }
  }
  return true;
}

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_AWAIT_EVENT_H_
