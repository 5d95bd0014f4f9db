#pragma once
// Checkpoints of a tuning run, written after every iteration and read back by --resume.
//
// A checkpoint is the record of every batch the optimizer asked for (as a digest) and the costs
// it was told, with the run's bookkeeping at the end of each iteration. Resuming replays the
// record into a fresh optimizer made from the same configuration and seed: an optimizer is a
// deterministic function of its setup and the costs it is told, so the replay restores its whole
// state (swarm, velocities, nests, random generator) without any plugin serializing itself, and
// the digests prove the replay asked for exactly the batches that were recorded.
//
// The file is a journal in JSON Lines: a header line (format, versions, the run's identity),
// then one line per batch and one per completed iteration, appended and flushed at the end of
// every iteration, so writing it costs the same at iteration 10 as at 10,000. It is created
// whole (temporary file renamed over the target); a reader keeps everything up to the last
// iteration line and ignores a torn last line (a run killed while appending) and the batches of
// an unfinished iteration.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fd_stream.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/tuning.hpp"

namespace tuner::app {

struct RecordedBatch {
  std::uint64_t digest = 0;  // of the candidates' bytes, in order
  std::vector<double> costs;
};

std::uint64_t batch_digest(const Batch& batch);

struct Checkpoint {
  std::string source;       // "checkpoint 'FILE'", for messages
  nlohmann::json identity;  // what the run was: config, problem, optimizer
  std::vector<RecordedBatch> batches;
  std::vector<std::string> record_lines;  // the batch and iteration lines up to the last iteration
  TuningResult state;                     // at the end of the last recorded iteration
};

// Reads and checks a checkpoint file; throws UsageError naming the file and what is wrong
// (unreadable, a symbolic link, FIFO or device, not a checkpoint, another format or tool
// version, inconsistent counts).
Checkpoint read_checkpoint(const std::string& path);

// The first path at which two JSON values differ, with both values ("config.seed is 1 there but
// 2 here"), for refusal messages; nothing when they are equal.
std::optional<std::string> first_difference(const nlohmann::json& was, const nlohmann::json& now,
                                            const std::string& at = "");

// Refuses (UsageError) a checkpoint whose run differs from `run` (RunIdentity::checkpoint_view),
// naming the first key that differs and both values. The plugin folders may differ
// (docs/reliability.md); a checkpoint that recorded more than checkpoint_view keeps (an older
// one) is compared as checkpoint_view would have recorded it.
void check_same_run(const Checkpoint& checkpoint, const nlohmann::json& run);

// Brings a fresh optimizer to the checkpoint's state by asking and telling every recorded batch.
// Throws UsageError if the optimizer asks for a batch other than the recorded one.
void replay(Optimizer& optimizer, const Checkpoint& checkpoint);

// Records the batches of a run and appends them, with the run's state, after every iteration.
class CheckpointWriter {
 public:
  // Creates the file (header, and the records of a resumed checkpoint); throws UsageError if it
  // cannot be written, before any work is done. Appends go to the file created, kept open: they
  // never follow what is at the path later (a symbolic link put there, another file).
  CheckpointWriter(std::filesystem::path path, const nlohmann::json& identity,
                   const Checkpoint* resumed = nullptr);
  void record(const Batch& batch, std::span<const double> costs);
  // Appends the batches recorded since the last call and the iteration `state` has just ended.
  void write(const TuningResult& state);

 private:
  std::filesystem::path path_;
  std::unique_ptr<FdStream> out_;
  std::string pending_;  // batch lines of the iteration in progress
};

}  // namespace tuner::app
