#include "cellfly/core/plan_result.hpp"

namespace cellfly::core {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Planned: return "planned";
    case PlanStatus::StartUncovered: return "start-uncovered";
    case PlanStatus::GoalUncovered: return "goal-uncovered";
    case PlanStatus::Disconnected: return "disconnected";
  }
  return "unknown";
}

std::string_view to_string(HandoverKind kind) { return kind == HandoverKind::Turning ? "turning" : "non-turning"; }

}  // namespace cellfly::core
