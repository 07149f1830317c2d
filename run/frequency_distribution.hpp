#pragma once
// A frequency sweep spread over the processes of a run (`mpirun -n P hydrobem solve`,
// core/process_group.hpp), each process using its own threads on its share (panel/'s sweep),
// and gathered on rank 0 into the result one process would have computed, bit for bit.
//
// The steps of a sweep are A(0) and A(inf) when asked for, then the frequencies in the request's
// order. They are shared in units: each limit, then each warm-start chain of the frequencies
// (panel/frequency_sweep.hpp: a chain's frequencies are solved in order, each but the first
// starting the iterative solver from the one before, so a chain never leaves its rank; with the
// direct method a chain is one frequency). Unit u goes to rank u mod P (round-robin: every rank
// gets a spread of the frequency range, which evens out a cost that grows with frequency; the
// split depends on nothing but the request, the chain length and P). A rank's share is whole
// chains in the request's order, all but the request's last one full, so panel/'s sweep cuts the
// share into the request's chains again: every frequency starts from the same one, whatever P.
// A small system's results do not depend on the thread count or on the other chains of a
// request, so the gathered sweep equals the one-process sweep to the last bit; a large one's do
// where the ranks have other thread counts than the one process.
//
// Nothing here knows MPI: the shares travel as messages (core/byte_message.hpp: the doubles'
// exact bits) through the ProcessGroup interface.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/process_group.hpp"
#include "panel/frequency_sweep.hpp"

namespace hydrobem::run {

// The steps of `request`: its limits, then its frequencies.
std::size_t sweep_steps(const panel::SweepRequest& request);

// The units of `request` in warm-start chains of `chain`: its limits, then its chains.
std::size_t sweep_units(const panel::SweepRequest& request, std::size_t chain);

// Unit `unit` of `request` (0 .. sweep_units - 1) as a request of its own: one limit, or one
// chain of frequencies, with all the headings (share_of with one unit per rank).
panel::SweepRequest unit_of(const panel::SweepRequest& request, std::size_t chain,
                            std::size_t unit);

// The steps (0 .. sweep_steps(request) - 1) that rank `rank` of `ranks` solves, in increasing
// order, when the frequencies go in warm-start chains of `chain` (panel::warm_start_chain).
std::vector<std::size_t> steps_of_rank(const panel::SweepRequest& request, std::size_t chain,
                                       int rank, int ranks);

// The part of `request` that rank `rank` of `ranks` solves: its limits and frequencies (whole
// chains of `chain`), in the request's order, with all the headings.
panel::SweepRequest share_of(const panel::SweepRequest& request, std::size_t chain, int rank,
                             int ranks);

// One process's solved share as a message for rank 0: the limits, the solved frequencies and the
// failed ones with their reasons; the potentials on the body (FrequencyResult's
// radiation_potential and diffraction_potential, for the mean drift and the field points) only
// `with_potentials`.
std::string encode_share(const panel::SweepRequest& share, const panel::SweepResult& solved,
                         bool with_potentials);

// What encode_share(share, solved, ...) encoded, back: its limits as `share` asks for them, its
// solved and failed frequencies in order. An internal error (HYDROBEM_VERIFY) for a message that
// is not one, or not of `share` (other limits, other frequencies, to the bit).
panel::SweepResult decode_share(const panel::SweepRequest& share, const std::string& message);

// Rank 0's whole sweep from every rank's message (rank order; each encode_share or, for a rank
// whose share threw, encode_error): what panel::solve_sweep(request) returns. Throws the error
// of the lowest rank that had one, and Cancelled with the frequencies finished on every rank
// when a rank was cancelled and none failed otherwise. `chain` as for share_of.
panel::SweepResult merge_shares(const panel::SweepRequest& request, std::size_t chain,
                                const std::vector<std::string>& messages);

// A FrequencyResult as a message and back (every double's bits kept); part of encode_share.
std::string encode_frequency(const panel::FrequencyResult& result, bool with_potentials);
panel::FrequencyResult decode_frequency(const std::string& message);

// Collective: every process of `group` calls `solve_share` with its share of `request` in
// chains of `chain` (panel::warm_start_chain of the surface it solves on: an exception it throws
// is caught and sent), then rank 0 gathers the shares and returns the whole sweep
// (merge_shares); the other ranks return std::nullopt, or throw what their own `solve_share`
// threw. With one process, `solve_share(request)` is the result, nothing encoded.
std::optional<panel::SweepResult> distributed_sweep(
    const ProcessGroup& group, const panel::SweepRequest& request, std::size_t chain,
    bool with_potentials,
    const std::function<panel::SweepResult(const panel::SweepRequest& share)>& solve_share);

}  // namespace hydrobem::run
