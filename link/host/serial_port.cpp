#include "lgmd/link/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace lgmd::link {

namespace {

struct BaudEntry {
  int baud;
  speed_t code;
};

constexpr BaudEntry kBauds[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},   {921600, B921600},
    {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
};

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw LinkError(name + ": " + problem);
}

std::string errno_text(int error) {
  switch (error) {
    case ENOENT: return "no such device or file";
    case EACCES: return "permission denied (on Linux, add yourself to the dialout group)";
    case EBUSY: return "device busy (another program has it open)";
    case ENXIO:
    case ENODEV: return "no such device (is the adapter plugged in?)";
    default: return std::strerror(error);
  }
}

speed_t speed_code(const std::string& name, int baud) {
  for (const BaudEntry& e : kBauds) {
    if (e.baud == baud) {
      return e.code;
    }
  }
  fail(name, "unsupported baud rate " + std::to_string(baud) + " (use one of " + supported_bauds() + ")");
}

int open_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC | O_NOCTTY, 0644);
  if (fd < 0) {
    fail(path, errno_text(errno));
  }
  return fd;
}

}  // namespace

bool baud_supported(int baud) {
  for (const BaudEntry& e : kBauds) {
    if (e.baud == baud) {
      return true;
    }
  }
  return false;
}

std::string supported_bauds() {
  std::string text;
  for (const BaudEntry& e : kBauds) {
    text += (text.empty() ? "" : ", ") + std::to_string(e.baud);
  }
  return text;
}

ByteStream::ByteStream(ByteStream&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      owned_(std::exchange(other.owned_, false)),
      tty_(other.tty_),
      name_(std::move(other.name_)) {}

ByteStream& ByteStream::operator=(ByteStream&& other) noexcept {
  if (this != &other) {
    if (owned_) {
      ::close(fd_);
    }
    fd_ = std::exchange(other.fd_, -1);
    owned_ = std::exchange(other.owned_, false);
    tty_ = other.tty_;
    name_ = std::move(other.name_);
  }
  return *this;
}

ByteStream::~ByteStream() {
  if (owned_) {
    ::close(fd_);
  }
}

void ByteStream::write_all(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      fail(name_, std::string("write failed: ") + errno_text(errno));
    }
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
}

std::size_t ByteStream::read_some(std::span<std::uint8_t> out) {
  for (;;) {
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n >= 0) {
      return static_cast<std::size_t>(n);
    }
    if (errno == EINTR) {
      continue;
    }
    if (tty_ && errno == EIO) {
      return 0;  // hang-up: the far end of the (pseudo-)terminal went away
    }
    fail(name_, std::string("read failed: ") + errno_text(errno));
  }
}

bool ByteStream::wait_readable(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  for (;;) {
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready >= 0) {
      return ready > 0;  // POLLIN, or POLLHUP/POLLERR: read_some returns at once either way
    }
    if (errno != EINTR) {
      fail(name_, std::string("poll failed: ") + errno_text(errno));
    }
  }
}

void ByteStream::drain() {
  if (tty_) {
    ::tcdrain(fd_);
  }
}

void ByteStream::discard_input() {
  if (tty_) {
    ::tcflush(fd_, TCIFLUSH);
  }
}

void configure_tty(int fd, const std::string& name, int baud) {
  const speed_t code = speed_code(name, baud);
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    fail(name, "not a serial port (tcgetattr failed)");
  }
  ::cfmakeraw(&tio);  // no echo, no line editing, no CR/LF translation, 8 bits
  tio.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;  // 8N1, ignore modem lines, enable the receiver
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;  // read() blocks for at least one byte
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, code) != 0 || ::cfsetospeed(&tio, code) != 0) {
    fail(name, "unsupported baud rate " + std::to_string(baud));
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    fail(name, std::string("cannot configure the port: ") + errno_text(errno));
  }
  // tcsetattr succeeds if any one change took: read the settings back to see the baud did.
  termios check{};
  if (::tcgetattr(fd, &check) != 0 || ::cfgetospeed(&check) != code || ::cfgetispeed(&check) != code) {
    fail(name, "the driver did not accept baud rate " + std::to_string(baud));
  }
  if ((check.c_cflag & CSIZE) != CS8 || (check.c_cflag & PARENB) != 0 || (check.c_lflag & ICANON) != 0) {
    fail(name, "the driver did not accept raw 8N1 mode");
  }
}

// Opens without blocking on the modem lines (a port without carrier would hang in open()), then
// makes reads and writes blocking again once CLOCAL is set.
static ByteStream open_tty_or_file(const std::string& path, int flags, int baud, bool must_be_tty) {
  speed_code(path, baud);  // an unsupported rate is reported before the device is touched
  struct stat before {};
  const bool char_device = ::stat(path.c_str(), &before) == 0 && S_ISCHR(before.st_mode);
  const int fd = open_path(path, flags | (char_device ? O_NONBLOCK : 0));
  const bool tty = ::isatty(fd) != 0;
  ByteStream stream(fd, true, path, tty);
  if (tty) {
    configure_tty(fd, path, baud);
  } else if (must_be_tty) {
    fail(path, "not a serial port (a tty was expected)");
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    fail(path, "is a directory");
  }
  const int fl = char_device ? ::fcntl(fd, F_GETFL) : 0;
  if (!char_device) {
    return stream;
  }
  if (fl < 0 || ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) != 0) {
    fail(path, std::string("cannot set blocking mode: ") + errno_text(errno));
  }
  return stream;
}

ByteStream open_serial(const std::string& device, int baud) {
  return open_tty_or_file(device, O_RDWR, baud, true);
}

ByteStream open_input(const std::string& path, int baud) {
  if (path == "-") {
    return ByteStream(STDIN_FILENO, false, "stdin", ::isatty(STDIN_FILENO) != 0);
  }
  return open_tty_or_file(path, O_RDONLY, baud, false);
}

ByteStream open_output(const std::string& path, int baud) {
  const bool device = path.rfind("/dev/", 0) == 0;
  // A character device outside /dev/ (socat's link=/tmp/ttyV0) is a port too: read and written, never truncated.
  struct stat st {};
  const bool char_device = ::stat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
  return open_tty_or_file(path, device || char_device ? O_RDWR : (O_WRONLY | O_CREAT | O_TRUNC), baud, device);
}

}  // namespace lgmd::link
