#include "run/frequency_distribution.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>

#include "core/byte_message.hpp"
#include "core/cancellation.hpp"
#include "core/error.hpp"

namespace hydrobem::run {
namespace {

// A rank's message starts with one of these: its share, or the error its share threw.
constexpr char kShare = 'S';
constexpr char kError = 'E';

// Every field of a sweep's result travels (encode_share, encode_frequency): one added to these
// structs changes their size and stops the build here until it is encoded too.
static_assert(sizeof(panel::FrequencyResult) == 256,
              "panel::FrequencyResult changed: encode and decode its new field in "
              "run/frequency_distribution.cpp, then update this size");
static_assert(sizeof(panel::SweepResult) == 112 && sizeof(panel::FailedFrequency) == 40,
              "panel::SweepResult or FailedFrequency changed: encode and decode the new field "
              "in run/frequency_distribution.cpp, then update these sizes");

struct DecodedShare {
  std::vector<Eigen::MatrixXd> limits;  // in the share's order: A(0), then A(inf)
  // One per frequency of the share, in its order: solved or failed.
  std::vector<std::optional<panel::FrequencyResult>> solved;
  std::vector<std::optional<panel::FailedFrequency>> failed;
};

DecodedShare decode_share(const std::string& message) {
  HYDROBEM_VERIFY(!message.empty() && message.front() == kShare, "not a share message");
  MessageReader in(message);
  in.get<char>();
  DecodedShare share;
  const auto limits = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < limits; ++k) share.limits.push_back(in.matrix<double>());
  const auto frequencies = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < frequencies; ++k) {
    if (in.get<std::uint8_t>() != 0) {
      share.solved.emplace_back(decode_frequency(in.text()));
      share.failed.emplace_back();
    } else {
      panel::FailedFrequency f;
      f.omega = in.get<double>();
      f.reason = in.text();
      share.solved.emplace_back();
      share.failed.emplace_back(std::move(f));
    }
  }
  HYDROBEM_VERIFY(in.at_end(), "share message longer than its content");
  return share;
}

}  // namespace

std::size_t sweep_steps(const panel::SweepRequest& request) {
  return (request.zero_frequency_limit ? 1 : 0) + (request.infinite_frequency_limit ? 1 : 0) +
         request.omega.size();
}

std::size_t sweep_units(const panel::SweepRequest& request, std::size_t chain) {
  HYDROBEM_VERIFY(chain > 0, "warm-start chains of 0 frequencies");
  return sweep_steps(request) - request.omega.size() + (request.omega.size() + chain - 1) / chain;
}

panel::SweepRequest unit_of(const panel::SweepRequest& request, std::size_t chain,
                            std::size_t unit) {
  const std::size_t units = sweep_units(request, chain);
  HYDROBEM_VERIFY(unit < units, "unit " << unit << " of " << units);
  return share_of(request, chain, static_cast<int>(unit), static_cast<int>(units));
}

std::vector<std::size_t> steps_of_rank(const panel::SweepRequest& request, std::size_t chain,
                                       int rank, int ranks) {
  HYDROBEM_VERIFY(ranks > 0 && rank >= 0 && rank < ranks, "rank " << rank << " of " << ranks);
  HYDROBEM_VERIFY(chain > 0, "warm-start chains of 0 frequencies");
  const std::size_t steps = sweep_steps(request);
  const std::size_t limits = steps - request.omega.size();
  const std::size_t chains = (request.omega.size() + chain - 1) / chain;
  std::vector<std::size_t> mine;
  for (std::size_t unit = static_cast<std::size_t>(rank); unit < limits + chains;
       unit += static_cast<std::size_t>(ranks)) {
    const std::size_t first = unit < limits ? unit : limits + (unit - limits) * chain;
    const std::size_t end = unit < limits ? first + 1 : std::min(first + chain, steps);
    for (std::size_t s = first; s < end; ++s) mine.push_back(s);
  }
  return mine;
}

panel::SweepRequest share_of(const panel::SweepRequest& request, std::size_t chain, int rank,
                             int ranks) {
  panel::SweepRequest share;
  share.headings_deg = request.headings_deg;
  share.zero_frequency_limit = false;
  share.infinite_frequency_limit = false;
  const std::size_t limits = sweep_steps(request) - request.omega.size();
  for (std::size_t s : steps_of_rank(request, chain, rank, ranks)) {
    if (s >= limits) {
      share.omega.push_back(request.omega[s - limits]);
    } else if (s == 0 && request.zero_frequency_limit) {
      share.zero_frequency_limit = true;
    } else {
      share.infinite_frequency_limit = true;
    }
  }
  return share;
}

std::string encode_frequency(const panel::FrequencyResult& r, bool with_potentials) {
  MessageWriter out;
  out.put(r.omega);
  out.put(r.added_mass);
  out.put(r.damping);
  out.put(r.excitation);
  out.put(r.froude_krylov);
  out.put(r.scattering);
  out.put(r.haskind);
  out.put(static_cast<std::uint8_t>(r.solver.method));
  out.put(static_cast<std::uint8_t>(r.solver.direct_fallback));
  out.put(static_cast<std::uint64_t>(r.solver.iterations.size()));
  for (int it : r.solver.iterations) out.put(static_cast<std::int32_t>(it));
  out.put(r.solver.max_residual);
  out.put(r.solver.compression_ratio);
  out.put(r.solver.operator_memory_bytes);
  out.put(static_cast<std::uint8_t>(with_potentials));
  if (with_potentials) {
    out.put(r.radiation_potential);
    out.put(static_cast<std::uint64_t>(r.diffraction_potential.size()));
    for (const Eigen::MatrixXcd& part : r.diffraction_potential) out.put(part);
  }
  return out.bytes();
}

panel::FrequencyResult decode_frequency(const std::string& message) {
  MessageReader in(message);
  panel::FrequencyResult r;
  r.omega = in.get<double>();
  r.added_mass = in.matrix<double>();
  r.damping = in.matrix<double>();
  r.excitation = in.matrix<std::complex<double>>();
  r.froude_krylov = in.matrix<std::complex<double>>();
  r.scattering = in.matrix<std::complex<double>>();
  r.haskind = in.matrix<std::complex<double>>();
  const auto method = in.get<std::uint8_t>();
  HYDROBEM_VERIFY(method <= static_cast<std::uint8_t>(panel::SolveMethod::Auto), "method " << int(method));
  r.solver.method = static_cast<panel::SolveMethod>(method);
  r.solver.direct_fallback = in.get<std::uint8_t>() != 0;
  const auto classes_solved = in.get<std::uint64_t>();
  for (std::uint64_t c = 0; c < classes_solved; ++c) r.solver.iterations.push_back(in.get<std::int32_t>());
  r.solver.max_residual = in.get<double>();
  r.solver.compression_ratio = in.get<double>();
  r.solver.operator_memory_bytes = in.get<double>();
  if (in.get<std::uint8_t>() != 0) {
    r.radiation_potential = in.matrix<std::complex<double>>();
    const auto classes = in.get<std::uint64_t>();
    for (std::uint64_t c = 0; c < classes; ++c) {
      r.diffraction_potential.push_back(in.matrix<std::complex<double>>());
    }
  }
  HYDROBEM_VERIFY(in.at_end(), "frequency message longer than its content");
  return r;
}

std::string encode_share(const panel::SweepRequest& share, const panel::SweepResult& solved,
                         bool with_potentials) {
  MessageWriter out;
  out.put(kShare);
  std::vector<const Eigen::MatrixXd*> limits;
  if (share.zero_frequency_limit) limits.push_back(&solved.added_mass_zero.value());
  if (share.infinite_frequency_limit) limits.push_back(&solved.added_mass_infinite.value());
  out.put(static_cast<std::uint64_t>(limits.size()));
  for (const Eigen::MatrixXd* m : limits) out.put(*m);
  // solve_sweep keeps the solved and the failed frequencies apart, each in request order: the
  // share's frequencies are an interleaving of the two, taken back in order.
  out.put(static_cast<std::uint64_t>(share.omega.size()));
  std::size_t s = 0, f = 0;
  for (double omega : share.omega) {
    if (s < solved.solved.size() && solved.solved[s].omega == omega) {
      out.put(std::uint8_t{1});
      out.put(encode_frequency(solved.solved[s++], with_potentials));
    } else {
      HYDROBEM_VERIFY(f < solved.failed.size() && solved.failed[f].omega == omega,
                      "omega = " << omega << " neither solved nor failed");
      out.put(std::uint8_t{0});
      out.put(solved.failed[f].omega);
      out.put(solved.failed[f++].reason);
    }
  }
  HYDROBEM_VERIFY(s == solved.solved.size() && f == solved.failed.size(),
                  "the sweep returned frequencies its share did not ask for");
  return out.bytes();
}

panel::SweepResult decode_share(const panel::SweepRequest& share, const std::string& message) {
  DecodedShare decoded = decode_share(message);
  const std::size_t limits = sweep_steps(share) - share.omega.size();
  HYDROBEM_VERIFY(decoded.limits.size() == limits && decoded.solved.size() == share.omega.size(),
                  "a message of " << decoded.limits.size() << " limits and "
                                  << decoded.solved.size() << " frequencies for a share of "
                                  << limits << " and " << share.omega.size());
  panel::SweepResult result;
  std::size_t next = 0;
  if (share.zero_frequency_limit) result.added_mass_zero = std::move(decoded.limits[next++]);
  if (share.infinite_frequency_limit) result.added_mass_infinite = std::move(decoded.limits[next]);
  for (std::size_t k = 0; k < share.omega.size(); ++k) {
    const double omega = decoded.solved[k] ? decoded.solved[k]->omega : decoded.failed[k]->omega;
    HYDROBEM_VERIFY(std::memcmp(&omega, &share.omega[k], sizeof omega) == 0,
                    "frequency " << k << " is omega = " << omega << ", not " << share.omega[k]);
    if (decoded.solved[k]) {
      result.solved.push_back(std::move(*decoded.solved[k]));
    } else {
      result.failed.push_back(std::move(*decoded.failed[k]));
    }
  }
  return result;
}

panel::SweepResult merge_shares(const panel::SweepRequest& request, std::size_t chain,
                                const std::vector<std::string>& messages) {
  const int ranks = static_cast<int>(messages.size());
  std::vector<std::string> errors;
  for (const std::string& m : messages) {
    HYDROBEM_VERIFY(!m.empty() && (m.front() == kShare || m.front() == kError), "bad message");
    if (m.front() == kError) errors.push_back(m.substr(1));
  }
  throw_first_error(errors);

  std::vector<DecodedShare> shares;
  for (const std::string& m : messages) shares.push_back(decode_share(m));
  std::vector<std::size_t> owner(sweep_steps(request));  // the rank of each step
  for (int r = 0; r < ranks; ++r) {
    for (std::size_t s : steps_of_rank(request, chain, r, ranks)) owner[s] = static_cast<std::size_t>(r);
  }
  std::vector<std::size_t> next_limit(messages.size()), next_frequency(messages.size());
  const std::size_t limits = sweep_steps(request) - request.omega.size();
  panel::SweepResult result;
  for (std::size_t s = 0; s < sweep_steps(request); ++s) {
    const std::size_t r = owner[s];
    DecodedShare& share = shares[r];
    if (s < limits) {
      HYDROBEM_VERIFY(next_limit[r] < share.limits.size(), "rank " << r << " lacks a limit");
      Eigen::MatrixXd& m = share.limits[next_limit[r]++];
      (s == 0 && request.zero_frequency_limit ? result.added_mass_zero
                                              : result.added_mass_infinite) = std::move(m);
      continue;
    }
    const std::size_t k = next_frequency[r]++;
    HYDROBEM_VERIFY(k < share.solved.size(), "rank " << r << " lacks a frequency");
    if (share.solved[k]) {
      result.solved.push_back(std::move(*share.solved[k]));
    } else {
      result.failed.push_back(std::move(*share.failed[k]));
    }
  }
  for (std::size_t r = 0; r < shares.size(); ++r) {
    HYDROBEM_VERIFY(next_limit[r] == shares[r].limits.size() &&
                        next_frequency[r] == shares[r].solved.size(),
                    "rank " << r << " sent steps beyond its share");
  }
  return result;
}

std::optional<panel::SweepResult> distributed_sweep(
    const ProcessGroup& group, const panel::SweepRequest& request, std::size_t chain,
    bool with_potentials,
    const std::function<panel::SweepResult(const panel::SweepRequest& share)>& solve_share) {
  if (group.size() == 1) return solve_share(request);
  const panel::SweepRequest share = share_of(request, chain, group.rank(), group.size());
  std::string message;
  std::exception_ptr error;
  try {
    message = encode_share(share, solve_share(share), with_potentials);
  } catch (...) {
    error = std::current_exception();
    message = kError + encode_error(error);
  }
  const std::vector<std::string> messages = group.gather(message);
  if (group.rank() != 0) {
    if (error) std::rethrow_exception(error);
    return std::nullopt;
  }
  if (error) {  // rank 0's own error comes first, as it was thrown
    try {
      std::rethrow_exception(error);
    } catch (const Cancelled&) {
      // counted with the other ranks' (merge_shares), unless one of them failed otherwise
    }
  }
  return merge_shares(request, chain, messages);
}

}  // namespace hydrobem::run
