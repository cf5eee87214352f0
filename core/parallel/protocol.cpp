#include "parallel/protocol.h"

#include <unistd.h>

namespace pronk::parallel::protocol {

std::string hello(const Hello& h) {
  WireWriter w = begin(Kind::hello);
  w.u64(h.fingerprint.build);
  w.u64(h.fingerprint.model);
  w.u64(h.fingerprint.job);
  w.text(h.fingerprint.job_name);
  w.u64(static_cast<std::uint64_t>(h.threads));
  w.u64(static_cast<std::uint64_t>(h.pid));
  w.text(h.host);
  return w.take();
}

Hello read_hello(WireReader& r) {
  Hello h;
  h.fingerprint.build = r.u64();
  h.fingerprint.model = r.u64();
  h.fingerprint.job = r.u64();
  h.fingerprint.job_name = r.text();
  h.threads = static_cast<int>(r.u64());
  h.pid = static_cast<std::int64_t>(r.u64());
  h.host = r.text();
  return h;
}

Hello hello_of_this_process(const Fingerprint& f, int threads) {
  Hello h;
  h.fingerprint = f;
  h.threads = threads;
  h.pid = ::getpid();
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  h.host = host;
  return h;
}

}  // namespace pronk::parallel::protocol
