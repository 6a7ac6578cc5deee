#pragma once
// Branching (thesis 5.4.1, Fig 5.14): bring a freshly loaded simulator to time t of a session
// node by restoring the keyframe at or before t and re-running the node's composed journal up to
// t. Deterministic, so the state at t is the one the node had.

#include <string>

#include "kernel/result.h"
#include "kernel/session.h"

namespace leme {

class Simulator;

Result prepareBranch(const Session& session, const SessionNode& parent, Nanoseconds at,
                     Simulator& simulator);

}  // namespace leme
