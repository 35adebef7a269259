#include "core/detection_result.h"

namespace ridgeline {

const char* CornerKindName(CornerKind kind) {
  switch (kind) {
    case CornerKind::kTip:
      return "tip";
    case CornerKind::kTerminus:
      return "terminus";
    case CornerKind::kTurn:
      return "turn";
    case CornerKind::kJunction:
      return "junction";
    case CornerKind::kOpenEnd:
      return "open_end";
  }
  return "unknown";
}

}  // namespace ridgeline
