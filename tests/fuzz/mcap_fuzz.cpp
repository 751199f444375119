// Fuzzes the reading of MCAP recordings as `vmsim play` reads them (a recording is a file users
// pass around): McapReader over the bytes (records, chunks compressed with zstd, lz4 or not at all,
// CRCs, a cut anywhere, lengths that lie), then every message decoded as the type its channel's
// topic carries (another type for channels of unknown topics, so that every decoder is reached).
// Besides crashes and sanitizer reports, a finding: a message that decodes, but whose
// re-serialisation does not decode again to the same bytes.

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/dds/cdr.h"
#include "runtime/dds/topic_types.h"
#include "runtime/log/mcap_reader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace vmsim;
using namespace vmsim::dds;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = memfd_create("mcap_fuzz", MFD_CLOEXEC);
  if (fd < 0) return 0;
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  try {
    McapReader reader("/proc/self/fd/" + std::to_string(fd));
    static CdrSerializer cdr;
    std::vector<char> scratch;
    long messages = 0;
    reader.read([&](const McapReader::Message& m) {
      const auto ch = reader.channels().find(m.channel_id);
      const TopicInfo* t = ch == reader.channels().end() ? nullptr : find_topic(ch->second.topic);
      const TopicType type = t != nullptr ? t->type : static_cast<TopicType>(m.channel_id % kNumTopicTypes);
      void* sample = decode_sample(type, m.data, scratch);
      if (sample != nullptr) {
        const auto once = cdr.serialize(type, sample);
        const std::vector<std::byte> first(once.begin(), once.end());
        dds_sample_free(sample, descriptor(type), DDS_FREE_ALL);
        void* again = decode_sample(type, first, scratch);
        if (again == nullptr)
          vmsim::fuzz::finding("mcap", "a decoded sample's own serialisation does not decode");
        const auto twice = cdr.serialize(type, again);
        if (std::vector<std::byte>(twice.begin(), twice.end()) != first)
          vmsim::fuzz::finding("mcap", "decode and serialise are not a fixed point");
        dds_sample_free(again, descriptor(type), DDS_FREE_ALL);
      }
      return ++messages < 100000;
    });
  } catch (const std::runtime_error&) {
    // not MCAP, or no header: refused by name, which is what bad input should get
  }
  ::close(fd);
  return 0;
}
