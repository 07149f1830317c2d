#include "core/process_group.hpp"

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "core/byte_message.hpp"
#include "core/cancellation.hpp"
#include "core/error.hpp"

namespace hydrobem {
namespace {

enum class ErrorKind : std::uint8_t { None, Input, Numerical, Cancelled, Other, Unexpected };

struct Decoded {
  ErrorKind kind = ErrorKind::None;
  std::string file, field, text;
  std::int64_t line = 0;
  std::uint64_t done = 0, total = 0;
};

Decoded decode(const std::string& message) {
  MessageReader in(message);
  Decoded d;
  d.kind = static_cast<ErrorKind>(in.get<std::uint8_t>());
  switch (d.kind) {
    case ErrorKind::None:
      break;
    case ErrorKind::Input:
      d.file = in.text();
      d.line = in.get<std::int64_t>();
      d.field = in.text();
      d.text = in.text();
      break;
    case ErrorKind::Cancelled:
      d.done = in.get<std::uint64_t>();
      d.total = in.get<std::uint64_t>();
      d.text = in.text();  // the steps' name
      break;
    case ErrorKind::Numerical:
    case ErrorKind::Other:
    case ErrorKind::Unexpected:
      d.text = in.text();
      break;
    default:
      HYDROBEM_VERIFY(false, "error message of kind " << static_cast<int>(d.kind));
  }
  HYDROBEM_VERIFY(in.at_end(), "error message longer than its content");
  return d;
}

[[noreturn]] void throw_decoded(const Decoded& d) {
  switch (d.kind) {
    case ErrorKind::Input: throw InputError(d.file, d.line, d.field, d.text);
    case ErrorKind::Numerical: throw NumericalError(d.text);
    case ErrorKind::Cancelled: throw Cancelled(d.done, d.total, d.text);
    case ErrorKind::Other: throw Error(d.text);
    default: throw std::runtime_error(d.text);
  }
}

}  // namespace

bool started_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

int launcher_rank() {
  for (const char* variable : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    if (const char* value = std::getenv(variable)) return std::atoi(value);
  }
  return 0;
}

std::string encode_error(std::exception_ptr error) {
  MessageWriter out;
  if (!error) {
    out.put(static_cast<std::uint8_t>(ErrorKind::None));
    return out.bytes();
  }
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Input));
    out.put(e.file());
    out.put(static_cast<std::int64_t>(e.line()));
    out.put(e.field());
    out.put(e.message());
  } catch (const NumericalError& e) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Numerical));
    out.put(std::string(e.what()));
  } catch (const Cancelled& e) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Cancelled));
    out.put(static_cast<std::uint64_t>(e.done()));
    out.put(static_cast<std::uint64_t>(e.total()));
    out.put(e.steps());
  } catch (const Error& e) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Other));
    out.put(std::string(e.what()));
  } catch (const std::exception& e) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Unexpected));
    out.put(std::string(e.what()));
  } catch (...) {
    out.put(static_cast<std::uint8_t>(ErrorKind::Unexpected));
    out.put(std::string("an exception of unknown type"));
  }
  return out.bytes();
}

void throw_encoded_error(const std::string& message) {
  const Decoded d = decode(message);
  if (d.kind != ErrorKind::None) throw_decoded(d);
}

void throw_first_error(const std::vector<std::string>& messages) {
  std::optional<Decoded> cancelled;
  for (const std::string& message : messages) {
    Decoded d = decode(message);
    if (d.kind == ErrorKind::None) continue;
    if (d.kind != ErrorKind::Cancelled) throw_decoded(d);
    if (cancelled) {
      cancelled->done += d.done;
      cancelled->total += d.total;
    } else {
      cancelled = std::move(d);
    }
  }
  if (cancelled) throw_decoded(*cancelled);
}

void throw_errors_together(const ProcessGroup& group, std::exception_ptr error) {
  if (group.size() == 1) {  // the error itself, of its own type
    if (error) std::rethrow_exception(error);
    return;
  }
  const std::vector<std::string> messages = group.gather(encode_error(error));
  std::string verdict;  // rank 0's: empty when no process had an error
  if (group.rank() == 0) {
    try {
      throw_first_error(messages);
    } catch (...) {
      verdict = encode_error(std::current_exception());
    }
  }
  verdict = group.broadcast(verdict);
  if (verdict.empty()) return;
  if (group.rank() == 0) throw_encoded_error(verdict);
  if (error) std::rethrow_exception(error);
  throw Error("stopped: another rank failed (rank 0 reports it)");
}

}  // namespace hydrobem
