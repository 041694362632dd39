// The ABA's hot path allocates nothing once AbaModel, AbaData and the result exist, nor
// does the CRBA path (targets/crba/) once its CrbaData and result exist.
// Every global operator new in this executable is counted, so this is a test of its
// own, without Catch2 (whose reporters allocate).
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include "generator/compile/Compiler.h"
#include "targets/aba/Aba.h"
#include "targets/crba/Crba.h"
#include "tests/support/RandomTree.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  if (void* p = std::aligned_alloc(static_cast<std::size_t>(a), (n + static_cast<std::size_t>(a) - 1) /
                                                                    static_cast<std::size_t>(a) *
                                                                    static_cast<std::size_t>(a)))
    return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace footmbs;

namespace {

int failures = 0;

// n calls of call(state, loading), which returns a q'' entry, on prepared states and
// loads; returns the allocations they made.
template <class Call>
long allocationsIn(const Model& model, bool tissue, int n, Call call) {
  std::mt19937_64 rng(42);
  std::vector<State> states;
  std::vector<Loading> loads;
  for (int k = 0; k < 16; ++k) {
    states.push_back(test::randomState(model, rng));
    loads.push_back(tissue ? test::randomTissueLoading(model, states.back(), rng) : test::randomLoading(model, rng));
  }
  double sink = 0;
  const long before = g_allocations.load();
  for (int k = 0; k < n; ++k) sink += call(states[k % 16], loads[k % 16]);
  const long made = g_allocations.load() - before;
  if (sink == 12345.678) std::puts("");  // keeps the calls from being optimized away
  return made;
}

// The ABA's forwardDynamics() (full) or accelerations().
long allocationsOver(const Model& model, bool tissue, int n, bool full = true) {
  const aba::AbaModel am(model);
  aba::AbaData ad(am);
  DynamicsResult out = aba::makeResult(am);
  return allocationsIn(model, tissue, n, [&](const State& s, const Loading& l) {
    if (full) aba::forwardDynamics(am, ad, s, l, out);
    else aba::accelerations(am, ad, s, l, out.qddot);
    return out.qddot[0];
  });
}

// The same for the CRBA path.
long crbaAllocationsOver(const Model& model, bool tissue, int n, bool full = true) {
  crba::CrbaData data(model);
  DynamicsResult out = crba::makeResult(model);
  return allocationsIn(model, tissue, n, [&](const State& s, const Loading& l) {
    if (full) crba::forwardDynamics(model, data, s, l, out);
    else crba::accelerations(model, data, s, l, out.qddot);
    return out.qddot[0];
  });
}

void expectNone(const char* what, long made) {
  std::printf("%-52s %ld allocations\n", what, made);
  if (made != 0) ++failures;
}

}  // namespace

int main() {
  test::RandomTreeOptions o;
  o.bodies = 12;
  expectNone("random tree, fixed base, 100000 calls:", allocationsOver(test::randomTree(3, o), false, 100000));
  expectNone("random tree, tissue on, 100000 calls:", allocationsOver(test::randomTree(3, o), true, 100000));
  o.free_base = true;
  expectNone("random tree, free base, 100000 calls:", allocationsOver(test::randomTree(4, o), false, 100000));
  const Model foot = compileAnatomyFile(std::string(FOOTMBS_SOURCE_DIR) + "/anatomy/scott-winter-1993.json");
  expectNone("Scott & Winter foot, 100000 calls:", allocationsOver(foot, true, 100000));
  expectNone("Scott & Winter foot, q'' alone, 100000 calls:", allocationsOver(foot, true, 100000, false));
  expectNone("random tree, free base, q'' alone, 100000 calls:",
             allocationsOver(test::randomTree(4, o), false, 100000, false));
  expectNone("CRBA path, Scott & Winter foot, 10000 calls:", crbaAllocationsOver(foot, true, 10000));
  expectNone("CRBA path, foot, q'' alone, 10000 calls:", crbaAllocationsOver(foot, true, 10000, false));
  expectNone("CRBA path, random tree, free base, 10000 calls:", crbaAllocationsOver(test::randomTree(4, o), false, 10000));
  // The counter must see allocations at all, or the zeros above prove nothing.
  const long before = g_allocations.load();
  { const aba::AbaModel am(foot); aba::AbaData ad(am); }
  if (g_allocations.load() == before) {
    std::puts("allocation counter is not working");
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
