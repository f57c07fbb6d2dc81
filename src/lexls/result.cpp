#include "crowdwalk/lexls/result.hpp"

namespace crowdwalk::lexls {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::kSolved: return "solved";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

}  // namespace crowdwalk::lexls
