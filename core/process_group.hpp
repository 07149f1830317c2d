#pragma once
// The processes that share one run: the ranks that `mpirun -n P hydrobem solve` starts, or this
// process alone. Libraries see them through this interface only, so none of them needs MPI: who
// am I (rank 0 prints and writes), how many are we, and one collective that brings every
// process's message to rank 0 and one that sends rank 0's to every process. The MPI implementation is built when MPI is found (HYDROBEM_MPI:
// core/process_group_mpi.cpp); apps/ joins the group (join_process_group).
//
// Errors cross processes as messages too (encode_error): an error on one rank is thrown on rank
// 0, which shows it, so that a failure anywhere stops the run with its message and a non-zero
// exit, and no process waits for one that gave up.
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace hydrobem {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;  // 0 .. size() - 1
  virtual int size() const = 0;
  // Collective (every process calls it, as often and in the same order as the others): rank 0
  // gets every process's `message` in rank order, the other ranks an empty vector.
  virtual std::vector<std::string> gather(const std::string& message) const = 0;
  // Collective: every process gets rank 0's `message` (the others' argument is ignored).
  virtual std::string broadcast(const std::string& message) const = 0;
};

// This process alone.
class SingleProcess final : public ProcessGroup {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> gather(const std::string& message) const override {
    return {message};
  }
  std::string broadcast(const std::string& message) const override { return message; }
};

// The processes of this run: MPI's ranks when this process was started by an MPI launcher
// (mpirun, mpiexec, srun: their environment variables), else this process alone. In a build
// without MPI, a process started by a launcher is refused (InputError): P copies of the whole
// run would write the same files. Defined by the hydrobem_core_processes library
// (process_group_mpi.cpp with MPI, process_group_single.cpp without); the MPI group initialises
// MPI and finalises it when destroyed, so it is made once, by the program.
std::unique_ptr<ProcessGroup> join_process_group();

// True when an MPI launcher started this process (Open MPI's OMPI_COMM_WORLD_SIZE, the PMI and
// PMIx variables of MPICH's Hydra and Slurm).
bool started_by_mpi_launcher();

// The rank an MPI launcher gave this process, from its environment (OMPI_COMM_WORLD_RANK,
// PMI_RANK, PMIX_RANK), without joining MPI; 0 when none is set.
int launcher_rank();

// An exception as a message and back: InputError (file, line, field, message), NumericalError,
// Cancelled (counts), any other hydrobem::Error or std::exception (its text; thrown back as
// hydrobem::Error or std::runtime_error). encode_error(nullptr) is the message of no error.
std::string encode_error(std::exception_ptr error);
// Throws the exception `message` encodes; returns when it encodes no error.
void throw_encoded_error(const std::string& message);
// On rank 0, with every process's encode_error message (rank order): throws the lowest rank's
// error, a cancellation only when no rank had another error (Cancelled with the counts of every
// rank's share summed);
// returns when no message holds an error.
void throw_first_error(const std::vector<std::string>& messages);

// Collective: every process passes the exception its part of a step threw (or nullptr). When any
// process had one, every process throws: rank 0 the lowest rank's error (a cancellation only
// when no rank had another error, its counts summed over the ranks), the other ranks their own
// or, where they had none, an Error saying that another rank failed. Returns when none had one.
// A process alone rethrows its own exception.
void throw_errors_together(const ProcessGroup& group, std::exception_ptr error);

}  // namespace hydrobem
