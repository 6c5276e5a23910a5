// Real serial ports for the detector link (Linux termios), and byte streams from files or stdin.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace lgmd::link {

/// A device or stream that cannot be opened, configured, read or written. what() is one line
/// naming the device: "/dev/ttyUSB0: no such device".
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True if termios can set `baud` (9600 ... 4000000, the standard rates).
bool baud_supported(int baud);

/// "9600, 19200, ..., 4000000", for messages.
std::string supported_bauds();

/// An open file descriptor: a tty in raw 8N1 mode, a regular file, a pipe or stdin/stdout.
class ByteStream {
 public:
  ByteStream() = default;
  ByteStream(int fd, bool owned, std::string name, bool tty)
      : fd_(fd), owned_(owned), tty_(tty), name_(std::move(name)) {}
  ByteStream(ByteStream&& other) noexcept;
  ByteStream& operator=(ByteStream&& other) noexcept;
  ByteStream(const ByteStream&) = delete;
  ByteStream& operator=(const ByteStream&) = delete;
  ~ByteStream();

  /// Writes all of `bytes` (blocking); throws LinkError on failure.
  void write_all(std::span<const std::uint8_t> bytes);
  /// Reads what is available (blocking for at least one byte). Returns 0 at the end of a file
  /// or pipe, or when a tty hangs up (the other end of a pseudo-terminal closed).
  std::size_t read_some(std::span<std::uint8_t> out);
  /// Waits up to `timeout_ms` (0: not at all, -1: forever) until read_some would not block: bytes
  /// have arrived, or the end or a hang-up has come. Returns false at the timeout.
  bool wait_readable(int timeout_ms);
  /// Reads what has already arrived, without waiting: 0 if nothing has (or at the end).
  std::size_t read_available(std::span<std::uint8_t> out) { return wait_readable(0) ? read_some(out) : 0; }
  /// Waits until written bytes have left (tcdrain on a tty).
  void drain();
  /// Drops what a tty has received but nobody has read yet (tcflush), e.g. answers to earlier requests.
  void discard_input();

  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] bool is_tty() const { return tty_; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  int fd_ = -1;
  bool owned_ = false;
  bool tty_ = false;
  std::string name_;
};

/// Sets the open tty `fd` to raw mode, 8N1, no flow control, at `baud`, and reads the speed back
/// (cfgetospeed after tcsetattr) to check the driver took it. Throws LinkError naming `name`.
void configure_tty(int fd, const std::string& name, int baud);

/// Opens a serial device for writing and reading: it must exist and be a tty.
ByteStream open_serial(const std::string& device, int baud);

/// Opens the input of `lgmd listen`: "-" is stdin; a tty is configured like open_serial; any
/// other path (a file or FIFO of recorded frames) is read as it is.
ByteStream open_input(const std::string& path, int baud);

/// Opens the output of `lgmd detect --serial`: a tty (any character device) is opened for writing
/// and reading and configured like open_serial; a path under /dev/ must be an existing tty; any
/// other path is a file of frames, created or truncated.
ByteStream open_output(const std::string& path, int baud);

}  // namespace lgmd::link
