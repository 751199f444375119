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
  options.domain_id = 68;  // a domain of its own (tests/dds uses 60-63 and 70-144, the soak test 65, the
                           // viewer's test 150-229)
  options.loopback = true;
  const auto participant = vmsim::dds::Participant::get(options);
  std::thread other([] { ++g_unsynchronised; });
  ++g_unsynchronised;
  other.join();
  return g_unsynchronised == 2 ? 0 : 1;
}
