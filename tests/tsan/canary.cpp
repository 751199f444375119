// The tsan preset's self-test: a deliberate data race in vmsim's own code while a Cyclone DDS
// participant's threads run. ThreadSanitizer must report it with the suppressions of
// tests/tsan_suppressions.txt in force, or those suppressions hide our code too.
#include <thread>

#include "runtime/dds/domain.h"

namespace {
int g_unsynchronised = 0;  // written by two threads with nothing ordering them: the race
}

int main() {
  vmsim::dds::DomainOptions options;
  options.domain_id = VMSIM_TEST_DOMAIN_TSAN_CANARY;  // tests/support/dds_domains.cmake
  options.loopback = true;
  const auto participant = vmsim::dds::Participant::get(options);
  std::thread other([] { ++g_unsynchronised; });
  ++g_unsynchronised;
  other.join();
  return g_unsynchronised == 2 ? 0 : 1;
}
