#pragma once
// The independent parts of a verification run (stance cases, random states, the passive
// simulation, the helper join modes) side by side on the machine's cores. Each task owns
// everything it writes, including its own engines (Simbody's systems and the ABA's
// workspace are never shared between threads; the compiled model and the loads are
// only read); the caller merges the results in a fixed order afterwards, so the output
// does not depend on how the tasks were scheduled.
#include <functional>
#include <vector>

namespace footmbs::verify {

// Runs every task once on up to `threads` threads (0: as many as the machine has
// cores), the calling thread being one of them. Tasks start in the order given, so the
// longest should come first. After all have ended, the exception of the first task (in
// the order given) that threw is rethrown.
void runTasks(const std::vector<std::function<void()>>& tasks, unsigned threads = 0);

}  // namespace footmbs::verify
