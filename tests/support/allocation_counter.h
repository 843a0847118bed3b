#pragma once
// Counts global operator new calls, for the "allocates nothing in the step" tests. Link the
// `rotorlab_test_allocation_counter` library into a test executable of its own: it replaces the
// global operator new/delete for the whole binary. The replacements live in their own translation
// unit so that they are never inlined into a caller (GCC would then warn about new/free pairs).

namespace rotorlab::testing {

// Starts counting from zero.
void StartCountingAllocations();
// Stops counting and returns the allocations seen since StartCountingAllocations().
long StopCountingAllocations();

}  // namespace rotorlab::testing
