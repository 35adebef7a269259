#ifndef RIDGELINE_CORE_STATUS_MACROS_H_
#define RIDGELINE_CORE_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

// Abseil 20220623 (Debian 12) ships no status macros; these are the project's
// only copies.

// Returns from the enclosing function if `expr` (an absl::Status) is not OK.
#define RIDGELINE_RETURN_IF_ERROR(expr)                    \
  do {                                                     \
    const ::absl::Status ridgeline_status_ = (expr);       \
    if (!ridgeline_status_.ok()) return ridgeline_status_; \
  } while (false)

#define RIDGELINE_STATUS_CONCAT_INNER_(a, b) a##b
#define RIDGELINE_STATUS_CONCAT_(a, b) RIDGELINE_STATUS_CONCAT_INNER_(a, b)

// `lhs = value of expr` if `expr` (an absl::StatusOr<T>) is OK; otherwise
// returns its status from the enclosing function.
#define RIDGELINE_ASSIGN_OR_RETURN(lhs, expr) \
  RIDGELINE_ASSIGN_OR_RETURN_IMPL_(           \
      RIDGELINE_STATUS_CONCAT_(ridgeline_statusor_, __LINE__), lhs, expr)

#define RIDGELINE_ASSIGN_OR_RETURN_IMPL_(statusor, lhs, expr) \
  auto statusor = (expr);                                     \
  if (!statusor.ok()) return std::move(statusor).status();    \
  lhs = std::move(statusor).value()

#endif  // RIDGELINE_CORE_STATUS_MACROS_H_
