#include "run/sweep_checkpoint.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <sstream>

#include "core/build_identity.hpp"
#include "core/byte_message.hpp"
#include "core/error.hpp"
#include "run/frequency_distribution.hpp"

namespace hydrobem::run {
namespace {

constexpr char kHeader = 'H';
constexpr char kUnit = 'U';

// SHA-256 (FIPS 180-4) of bytes fed in pieces, through OpenSSL's EVP interface.
class Sha256 {
 public:
  Sha256() : context_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    HYDROBEM_VERIFY(context_ && EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) == 1,
                    "OpenSSL's SHA-256 is not available");
  }
  void add(const void* data, std::size_t size) {
    HYDROBEM_VERIFY(EVP_DigestUpdate(context_.get(), data, size) == 1, "SHA-256 update");
  }
  template <class T>
  void add_values(const std::vector<T>& values) {
    add(values.data(), values.size() * sizeof(T));
  }
  std::string finish() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    HYDROBEM_VERIFY(EVP_DigestFinal_ex(context_.get(), digest, &size) == 1, "SHA-256 final");
    return std::string(reinterpret_cast<const char*>(digest), size);
  }

 private:
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context_;
};

std::string sha256(const std::string& bytes) {
  Sha256 hash;
  hash.add(bytes.data(), bytes.size());
  return hash.finish();
}

void add_panels(Sha256& hash, const panel::PanelSet& panels) {
  const std::uint64_t count = panels.count();
  hash.add(&count, sizeof count);
  for (const auto& corners : panels.corners) {
    for (const Eigen::Vector3d& c : corners) hash.add(c.data(), 3 * sizeof(double));
  }
}

// "19, 180 to 270 deg" (or the one value).
std::string range_text(const std::vector<double>& values, const char* unit) {
  std::ostringstream text;
  text.precision(6);
  text << values.size();
  if (!values.empty()) {
    text << ", " << values.front();
    if (values.size() > 1) text << " to " << values.back();
    text << ' ' << unit;
  }
  return text.str();
}

// Every option of the solver, exactly (%.17g), in one text: its SHA-256 is the field's digest.
std::string solver_text(const panel::SolverOptions& o, std::size_t chain) {
  std::ostringstream text;
  text.precision(17);
  text << "method " << panel::to_string(o.method) << " (iterative above " << o.iterative_above_deep
       << " unknowns in deep water, " << o.iterative_above_finite_depth << " in finite depth), symmetry " << o.use_symmetry << ", lid "
       << o.remove_irregular_frequencies << ", lid panel size " << o.lid_panel_size
       << ", quadrature tolerance " << o.quadrature_tolerance << ", memory limit "
       << o.memory_limit_bytes << ", concurrent frequencies " << o.concurrent_frequencies
       << ", GMRES tolerance " << o.iterative_tolerance << ", GMRES iterations "
       << o.iterative_max_iterations << ", restart " << o.iterative_restart
       << ", near field factor " << o.near_field_factor << ", compressed above "
       << o.compressed_above << ", compression tolerance " << o.compression_tolerance
       << ", warm-start chains of " << chain;
  return text.str();
}

FingerprintField field(std::string name, std::string summary, std::string digest) {
  return {std::move(name), std::move(summary), std::move(digest)};
}

std::string header_message(const SweepFingerprint& fingerprint) {
  MessageWriter out;
  out.put(kHeader);
  out.put(kCheckpointFormat);
  out.put(static_cast<std::uint64_t>(fingerprint.size()));
  for (const FingerprintField& f : fingerprint) {
    out.put(f.name);
    out.put(f.summary);
    out.put(f.digest);
  }
  return out.bytes();
}

// The fields that differ between `then` and `now`, as "its frequencies (then ...; now ...)".
std::string differences(const SweepFingerprint& then, const SweepFingerprint& now) {
  std::string text;
  const auto add = [&](const std::string& item) { text += (text.empty() ? "" : ", ") + item; };
  for (const FingerprintField& n : now) {
    const auto t = std::find_if(then.begin(), then.end(),
                                [&](const FingerprintField& f) { return f.name == n.name; });
    if (t == then.end()) {
      add("its " + n.name + " (not in the checkpoint; now " + n.summary + ")");
    } else if (t->digest != n.digest) {
      add("its " + n.name + " (then " + t->summary + "; now " + n.summary + ")");
    }
  }
  for (const FingerprintField& t : then) {
    if (std::none_of(now.begin(), now.end(), [&](const FingerprintField& f) { return f.name == t.name; })) {
      add("its " + t.name + " (then " + t.summary + "; not in this run)");
    }
  }
  return text;
}

// What is wrong with a solved frequency of a checkpoint for this sweep ("" when nothing).
std::string shape_problem(const panel::FrequencyResult& r, const SweepShape& s) {
  const auto modes = static_cast<Eigen::Index>(s.modes);
  const auto headings = static_cast<Eigen::Index>(s.headings);
  const auto panels = static_cast<Eigen::Index>(s.body_panels);
  const auto is = [](const auto& m, Eigen::Index rows, Eigen::Index cols) {
    return m.rows() == rows && m.cols() == cols;
  };
  if (!is(r.added_mass, modes, modes) || !is(r.damping, modes, modes)) return "A or B of another size";
  for (const Eigen::MatrixXcd* x : {&r.excitation, &r.froude_krylov, &r.scattering, &r.haskind}) {
    if (!is(*x, modes, headings)) return "an excitation of another size";
  }
  if (s.with_potentials) {
    if (!is(r.radiation_potential, panels, modes) ||
        r.diffraction_potential.size() != static_cast<std::size_t>(s.classes)) {
      return "potentials of another size";
    }
    for (const Eigen::MatrixXcd& d : r.diffraction_potential) {
      if (!is(d, panels, headings)) return "potentials of another size";
    }
  }
  return "";
}

struct Counts {
  std::size_t steps = 0, frequencies = 0;
};
Counts counts_of(const panel::SweepRequest& unit) {
  return {sweep_steps(unit), unit.omega.size()};
}

}  // namespace

SweepFingerprint sweep_fingerprint(const panel::BoundarySurface& surface,
                                   const panel::SweepRequest& request,
                                   const panel::SolverOptions& options, bool with_potentials) {
  SweepFingerprint fingerprint;
  const std::string program =
      build_identity() + ", checkpoint format " + std::to_string(kCheckpointFormat);
  fingerprint.push_back(field("program", program, sha256(program)));

  Sha256 panels;
  add_panels(panels, surface.body);
  add_panels(panels, surface.lid);
  const std::uint8_t planes[2] = {surface.symmetry.x_plane, surface.symmetry.y_plane};
  panels.add(planes, sizeof planes);
  panels.add_values(surface.body_panels);
  const std::int64_t normals[2] = {surface.mode_normal.rows(), surface.mode_normal.cols()};
  panels.add(normals, sizeof normals);
  panels.add(surface.mode_normal.data(), sizeof(double) * static_cast<std::size_t>(surface.mode_normal.size()));
  std::ostringstream panel_text;
  panel_text << surface.body.count() << " body and " << surface.lid.count()
             << " lid panels as solved, " << surface.bodies() << " bod"
             << (surface.bodies() == 1 ? "y" : "ies") << ", symmetry planes"
             << (surface.symmetry.x_plane ? " x = 0" : "") << (surface.symmetry.y_plane ? " y = 0" : "")
             << (surface.symmetry.copies() == 1 ? " none" : "");
  fingerprint.push_back(field("panels", panel_text.str(), panels.finish()));

  const std::vector<double> water = {options.depth, options.rho, options.g};
  Sha256 water_hash;
  water_hash.add_values(water);
  std::ostringstream water_text;
  water_text.precision(6);
  water_text << "depth " << options.depth << " m, rho " << options.rho << " kg/m^3, g "
             << options.g << " m/s^2";
  fingerprint.push_back(field("water", water_text.str(), water_hash.finish()));

  Sha256 omega;
  omega.add_values(request.omega);
  fingerprint.push_back(field("frequencies", range_text(request.omega, "rad/s"), omega.finish()));
  Sha256 headings;
  headings.add_values(request.headings_deg);
  fingerprint.push_back(field("headings", range_text(request.headings_deg, "deg"), headings.finish()));
  const std::string limits = request.zero_frequency_limit && request.infinite_frequency_limit
                                 ? "A(0) and A(inf)"
                             : request.zero_frequency_limit     ? "A(0)"
                             : request.infinite_frequency_limit ? "A(inf)"
                                                                : "none";
  fingerprint.push_back(field("limits", limits, sha256(limits)));
  const std::string solver = solver_text(options, panel::warm_start_chain(surface, options));
  fingerprint.push_back(field("solver options", solver, sha256(solver)));
  const std::string potentials = with_potentials ? "kept (for the mean drift or field points)"
                                                 : "not kept";
  fingerprint.push_back(field("potentials", potentials, sha256(potentials)));
  const panel::SweepThreads threads = panel::sweep_threads(surface, options);
  const std::string thread_text =
      panel::single_threaded_systems(surface, options)
          ? std::string("each system on one thread (the same numbers with any thread count)")
          : std::to_string(threads.openmp) + " OpenMP and " + std::to_string(threads.blas) +
                " OpenBLAS threads (large systems round by thread count: OMP_NUM_THREADS)";
  fingerprint.push_back(field("threads", thread_text, sha256(thread_text)));
  return fingerprint;
}

SweepShape sweep_shape(const panel::BoundarySurface& surface, const panel::SweepRequest& request,
                       bool with_potentials) {
  SweepShape shape;
  shape.modes = surface.modes();
  shape.headings = request.headings_deg.size();
  shape.body_panels = surface.body.count();
  shape.classes = surface.symmetry.copies();
  shape.with_potentials = with_potentials;
  return shape;
}

std::filesystem::path checkpoint_path(const RunSpec& spec) {
  return spec.output_folder / (spec.output_prefix + ".checkpoint");
}

std::optional<std::map<std::size_t, panel::SweepResult>> read_checkpoint(
    const std::filesystem::path& path, const SweepFingerprint& fingerprint,
    const panel::SweepRequest& request, std::size_t chain, const SweepShape& shape,
    std::uint64_t* end) {
  const RecordFile file = read_record_file(path, kCheckpointMagic);
  if (end) *end = file.end;
  if (file.records.empty()) return std::nullopt;
  const auto refuse = [&](std::size_t record, const std::string& what) -> InputError {
    return InputError(path.string(), 0, "",
                      "the record at byte offset " + std::to_string(file.offsets[record]) + " " + what +
                          ": the checkpoint cannot be trusted; delete it to solve the run from the start");
  };
  SweepFingerprint then;
  try {
    MessageReader in(file.records.front());
    if (in.get<char>() != kHeader) throw refuse(0, "is not a checkpoint's fingerprint");
    const auto format = in.get<std::uint32_t>();
    if (format != kCheckpointFormat) {
      throw InputError(path.string(), 0, "",
                       "a checkpoint of format " + std::to_string(format) + ", not " +
                           std::to_string(kCheckpointFormat) +
                           ": written by another build of hydrobem; delete it to solve the run from the start");
    }
    const auto fields = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < fields; ++k) {
      FingerprintField f;
      f.name = in.text();
      f.summary = in.text();
      f.digest = in.text();
      then.push_back(std::move(f));
    }
    if (!in.at_end()) throw refuse(0, "is longer than a fingerprint");
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw refuse(0, std::string("cannot be read back (") + e.what() + ")");
  }
  const std::string changed = differences(then, fingerprint);
  if (!changed.empty()) {
    throw InputError(path.string(), 0, "",
                     "the run changed since this checkpoint was written, so it is not resumed: " +
                         changed + "; run it as it was, or delete the checkpoint to solve the run from the start");
  }
  const std::size_t units = sweep_units(request, chain);
  std::map<std::size_t, panel::SweepResult> finished;
  for (std::size_t r = 1; r < file.records.size(); ++r) {
    try {
      MessageReader in(file.records[r]);
      if (in.get<char>() != kUnit) throw refuse(r, "is not a unit");
      const auto unit = in.get<std::uint64_t>();
      if (unit >= units) throw refuse(r, "holds unit " + std::to_string(unit) + " of a sweep of " + std::to_string(units));
      if (finished.count(unit)) throw refuse(r, "holds unit " + std::to_string(unit) + " a second time");
      const std::string share = in.text();
      if (!in.at_end()) throw refuse(r, "is longer than its unit");
      panel::SweepResult part = decode_share(unit_of(request, chain, unit), share);
      for (const panel::FrequencyResult& f : part.solved) {
        const std::string problem = shape_problem(f, shape);
        if (!problem.empty()) throw refuse(r, "holds " + problem + " than this sweep's");
      }
      const auto modes = static_cast<Eigen::Index>(shape.modes);
      for (const auto* limit : {&part.added_mass_zero, &part.added_mass_infinite}) {
        if (*limit && ((*limit)->rows() != modes || (*limit)->cols() != modes)) {
          throw refuse(r, "holds a limit of another size than this sweep's");
        }
      }
      finished.emplace(unit, std::move(part));
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw refuse(r, std::string("cannot be read back (") + e.what() + ")");
    }
  }
  return finished;
}

std::map<std::size_t, panel::SweepResult> SweepCheckpoint::open(const SweepFingerprint& fingerprint,
                                                                const panel::SweepRequest& request,
                                                                std::size_t chain,
                                                                const SweepShape& shape) {
  request_ = request;
  chain_ = chain;
  with_potentials_ = shape.with_potentials;
  std::error_code error;
  const bool there = std::filesystem::exists(path_, error);
  if (there && record_file_in_use(path_)) {
    throw InputError(path_.string(), 0, "",
                     "another process is writing this checkpoint: a run of the same output is "
                     "under way");
  }
  if (there && !resume_) {
    throw InputError(path_.string(), 0, "",
                     "an interrupted run left this checkpoint: resume it (hydrobem solve --resume) "
                     "or delete it to solve the run from the start");
  }
  std::map<std::size_t, panel::SweepResult> finished;
  if (there) {
    std::uint64_t end = 0;
    if (auto units = read_checkpoint(path_, fingerprint, request, chain, shape, &end)) {
      finished = std::move(*units);
      writer_.emplace(RecordWriter::continue_after(path_, end));
    }
  }
  if (!writer_) {  // none there, or torn before its fingerprint was written
    const std::filesystem::path folder = path_.parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder, error);
    if (error) throw InputError(folder.string(), 0, "", "cannot be created: " + error.message());
    writer_.emplace(RecordWriter::create(path_, kCheckpointMagic));
    writer_->append(header_message(fingerprint));
  }
  for (const auto& [unit, part] : finished) {
    const Counts c = counts_of(unit_of(request, chain, unit));
    resumed_steps_ += c.steps;
    resumed_frequencies_ += c.frequencies;
  }
  kept_steps_ = resumed_steps_;
  kept_frequencies_ = resumed_frequencies_;
  return finished;
}

void SweepCheckpoint::record(std::size_t unit, const panel::SweepResult& part) {
  HYDROBEM_VERIFY(writer_, "a unit recorded before the checkpoint was opened");
  const panel::SweepRequest request = unit_of(request_, chain_, unit);
  MessageWriter out;
  out.put(kUnit);
  out.put(static_cast<std::uint64_t>(unit));
  out.put(encode_share(request, part, with_potentials_));
  writer_->append(out.bytes());
  const Counts c = counts_of(request);
  kept_steps_ += c.steps;
  kept_frequencies_ += c.frequencies;
}

bool SweepCheckpoint::complete() const {
  return writer_.has_value() && kept_steps_ == sweep_steps(request_);
}

std::optional<std::string> SweepCheckpoint::remove() {
  writer_.reset();
  std::error_code error;
  std::filesystem::remove(path_, error);
  if (error) return "the checkpoint " + path_.string() + " could not be removed: " + error.message();
  return std::nullopt;
}

panel::SweepResult checkpointed_sweep(SweepCheckpoint& checkpoint,
                                      const panel::BoundarySurface& surface,
                                      const panel::SweepRequest& request,
                                      const panel::SolverOptions& options, bool with_potentials,
                                      const panel::SweepProgress& progress,
                                      const Cancellation* cancel) {
  const std::size_t chain = panel::warm_start_chain(surface, options);
  std::map<std::size_t, panel::SweepResult> finished =
      checkpoint.open(sweep_fingerprint(surface, request, options, with_potentials), request, chain,
                      sweep_shape(surface, request, with_potentials));
  // The units left, as one request of whole chains in the request's order (all but the request's
  // last one full), which panel's sweep cuts into the same chains again: every frequency starts
  // from the same one as in the whole request (as a rank's share, run/frequency_distribution.hpp).
  std::vector<std::size_t> left;
  panel::SweepRequest rest;
  rest.headings_deg = request.headings_deg;
  rest.zero_frequency_limit = rest.infinite_frequency_limit = false;
  const std::size_t units = sweep_units(request, chain);
  for (std::size_t u = 0; u < units; ++u) {
    if (finished.count(u)) continue;
    left.push_back(u);
    const panel::SweepRequest unit = unit_of(request, chain, u);
    rest.zero_frequency_limit |= unit.zero_frequency_limit;
    rest.infinite_frequency_limit |= unit.infinite_frequency_limit;
    rest.omega.insert(rest.omega.end(), unit.omega.begin(), unit.omega.end());
  }
  panel::SweepResult solved;
  if (!left.empty()) {
    const std::size_t resumed = checkpoint.resumed_steps(), total = sweep_steps(request);
    panel::SweepProgress counted;
    if (progress) counted = [&](std::size_t done, std::size_t) { progress(resumed + done, total); };
    try {
      solved = panel::solve_sweep(surface, rest, options, counted, cancel,
                                  [&](std::size_t unit, const panel::SweepResult& part) {
                                    checkpoint.record(left[unit], part);
                                  });
    } catch (const Cancelled& c) {
      throw Cancelled(c.done() + checkpoint.resumed_frequencies(), request.omega.size(), c.steps());
    }
  }
  // The whole sweep in request order: each unit from the checkpoint or from the sweep just done
  // (whose solved and failed frequencies are each in request order, taken back as the units ask).
  panel::SweepResult result;
  std::size_t s = 0, f = 0;
  for (std::size_t u = 0; u < units; ++u) {
    const auto from_file = finished.find(u);
    panel::SweepResult& source = from_file != finished.end() ? from_file->second : solved;
    const panel::SweepRequest unit = unit_of(request, chain, u);
    if (unit.zero_frequency_limit) result.added_mass_zero = std::move(source.added_mass_zero);
    if (unit.infinite_frequency_limit) result.added_mass_infinite = std::move(source.added_mass_infinite);
    if (from_file != finished.end()) {
      for (auto& r : source.solved) result.solved.push_back(std::move(r));
      for (auto& r : source.failed) result.failed.push_back(std::move(r));
      continue;
    }
    for (double omega : unit.omega) {
      if (s < solved.solved.size() && solved.solved[s].omega == omega) {
        result.solved.push_back(std::move(solved.solved[s++]));
      } else {
        HYDROBEM_VERIFY(f < solved.failed.size() && solved.failed[f].omega == omega,
                        "omega = " << omega << " neither solved nor failed");
        result.failed.push_back(std::move(solved.failed[f++]));
      }
    }
  }
  return result;
}

}  // namespace hydrobem::run
