#include "frame_process.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "frame_drawer.h"
#include "frame_wire.h"
#include "render/gl_loader.h"
#include "render/offscreen_context.h"
#include "render/render_error.h"

namespace pronk::app {
namespace {

// A message: its length (u64), its kind, then its bytes.
enum class Kind : std::uint8_t { Ready = 1, Frame = 2, Error = 3, Job = 4 };

std::string system_error(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

void send_all(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    // MSG_NOSIGNAL: a peer that has gone is an error here, not a SIGPIPE that ends the program.
    const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw render::RenderError(system_error("drawing process: cannot send"));
    p += k;
    n -= std::size_t(k);
  }
}

// False at the end of the stream before the first byte.
bool receive_all(int fd, void* data, std::size_t n, bool eof_ok) {
  auto* p = static_cast<char*>(data);
  const std::size_t wanted = n;
  while (n > 0) {
    const ssize_t k = ::recv(fd, p, n, 0);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) throw render::RenderError(system_error("drawing process: cannot receive"));
    if (k == 0) {
      if (eof_ok && n == wanted) return false;
      throw render::RenderError("a drawing process ended in the middle of a message");
    }
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

void send_head(int fd, std::uint64_t length, Kind kind) {
  send_all(fd, &length, sizeof length);
  send_all(fd, &kind, sizeof kind);
}

void send_message(int fd, Kind kind, const void* data, std::size_t n) {
  send_head(fd, n, kind);
  if (n > 0) send_all(fd, data, n);
}

// A message's length and kind; false when the peer closed the socket between messages.
bool receive_head(int fd, std::uint64_t& length, Kind& kind, bool eof_ok) {
  if (!receive_all(fd, &length, sizeof length, eof_ok)) return false;
  if (length > (std::uint64_t{1} << 32)) throw render::RenderError("a drawing process sent a message of absurd length");
  receive_all(fd, &kind, sizeof kind, false);
  return true;
}

// The `length` bytes after a message's head.
void receive_body(int fd, std::uint64_t length, std::string& data) {
  data.resize(std::size_t(length));
  if (length > 0) receive_all(fd, data.data(), data.size(), false);
}

bool receive_message(int fd, Kind& kind, std::string& data, bool eof_ok) {
  std::uint64_t length = 0;
  if (!receive_head(fd, length, kind, eof_ok)) return false;
  receive_body(fd, length, data);
  return true;
}

// A drawn frame: its header, then its buffers straight from its vectors.
void send_frame(int fd, DrawnFrame& frame) {
  const FrameHeader header = header_of(frame);
  shape_frame(header, frame);   // the buffers are the header's sizes
  const std::vector<Span> buffers = frame_buffers(frame);
  std::uint64_t length = sizeof header;
  for (const Span& b : buffers) length += b.size;
  send_head(fd, length, Kind::Frame);
  send_all(fd, &header, sizeof header);
  for (const Span& b : buffers)
    if (b.size > 0) send_all(fd, b.data, b.size);
}

// The rest of a Frame message of `length` bytes, straight into `frame`'s vectors.
void receive_frame(int fd, std::uint64_t length, DrawnFrame& frame) {
  FrameHeader header;
  if (length < sizeof header) throw render::RenderError("a drawing process sent a frame without its header");
  receive_all(fd, &header, sizeof header, false);
  shape_frame(header, frame);
  const std::vector<Span> buffers = frame_buffers(frame);
  std::uint64_t expected = sizeof header;
  for (const Span& b : buffers) expected += b.size;
  if (expected != length) throw render::RenderError("a drawing process sent a frame whose size does not match its header");
  for (const Span& b : buffers)
    if (b.size > 0) receive_all(fd, b.data, b.size, false);
}

// The child: draws the jobs that arrive until the parent closes the socket.
[[noreturn]] void serve(int fd, int width, int height, const render::RenderSettings& settings, bool overlay,
                        const model::RobotModel* robot) {
  int status = 0;
  try {
    FrameDrawer drawer(width, height, settings, overlay);
    const std::string name = render::gl_renderer_string();
    send_message(fd, Kind::Ready, name.data(), name.size());
    std::string in;
    FrameJob job;
    DrawnFrame frame;
    Kind kind{};
    while (receive_message(fd, kind, in, true)) {
      if (kind != Kind::Job) throw render::RenderError("a drawing process was sent something other than a frame");
      decode_job(in, robot, job);
      drawer.draw(job, frame);
      send_frame(fd, frame);
    }
  } catch (const std::exception& e) {
    try {
      send_message(fd, Kind::Error, e.what(), std::strlen(e.what()));
    } catch (...) {
    }
    status = 1;
  } catch (...) {
    status = 1;
  }
  // _exit: no atexit handlers or stdio flushes of the parent's state, which the fork copied.
  ::_exit(status);
}

}  // namespace

DrawingProcess::DrawingProcess(int width, int height, const render::RenderSettings& settings, bool overlay,
                               const model::RobotModel* robot) {
  if (render::OffscreenContext::made_in_this_process())
    throw render::RenderError("cannot start a drawing process: this process has made an OpenGL context, and a child "
                              "forked now would inherit llvmpipe's locks without its threads");
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw render::RenderError(system_error("cannot make a socket for a drawing process"));
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw render::RenderError(system_error("cannot start a drawing process"));
  }
  if (pid_ == 0) {
    // The child keeps only its end of the socket (and the standard streams): an inherited
    // end of another child's socket would keep that child from seeing its parent close it.
    const int fd = fds[1];
    ::close_range(3, unsigned(fd) - 1, 0);
    ::close_range(unsigned(fd) + 1, ~0U, 0);
    // Ctrl-C is the parent's to handle (it stops between frames and closes this socket),
    // and a parent that dies takes its drawing processes along.
    std::signal(SIGINT, SIG_IGN);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    serve(fd, width, height, settings, overlay, robot);
  }
  ::close(fds[1]);
  socket_ = fds[0];
  Kind kind{};
  try {
    if (!receive_message(socket_, kind, message_bytes_, true))
      throw render::RenderError("a drawing process ended before it was ready");
    if (kind == Kind::Error) throw render::RenderError(message_bytes_);
    if (kind != Kind::Ready) throw render::RenderError("a drawing process did not say it was ready");
    renderer_name_ = message_bytes_;
  } catch (...) {
    close_and_wait();
    throw;
  }
}

DrawingProcess::~DrawingProcess() { close_and_wait(); }

void DrawingProcess::close_and_wait() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
}

bool DrawingProcess::send(const FrameJob& job) {
  if (socket_ < 0) throw render::RenderError("the drawing process has ended");
  job_bytes_.clear();
  encode_job(job, job_bytes_);
  const std::string& bytes = job_bytes_.bytes();
  if (in_flight_ > 0 && bytes.size() > kSendAheadBytes) return false;
  send_message(socket_, Kind::Job, bytes.data(), bytes.size());
  ++in_flight_;
  return true;
}

void DrawingProcess::receive(DrawnFrame& out) {
  if (socket_ < 0) throw render::RenderError("the drawing process has ended");
  if (in_flight_ == 0) throw render::RenderError("no frame is being drawn to receive");
  --in_flight_;
  Kind kind{};
  std::uint64_t length = 0;
  if (!receive_head(socket_, length, kind, true)) throw render::RenderError("a drawing process ended while drawing");
  if (kind == Kind::Frame) return receive_frame(socket_, length, out);
  receive_body(socket_, length, message_bytes_);
  if (kind == Kind::Error) throw render::RenderError(message_bytes_);
  throw render::RenderError("a drawing process sent something other than a frame");
}

double DrawingProcess::cpu_s() const {
  if (pid_ <= 0) return 0.0;
  std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the command name (which may hold spaces, so counted from its ')'):
  // state is field 3, utime and stime are 14 and 15, in clock ticks.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i)
    if (i >= 14) ticks += std::atof(field.c_str());
  return ticks / double(::sysconf(_SC_CLK_TCK));
}

}  // namespace pronk::app
