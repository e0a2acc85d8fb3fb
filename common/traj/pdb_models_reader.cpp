#include "common/traj/pdb_models_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

#include "common/base/error.h"
#include "common/chem/structure_io.h"

namespace ocular {

namespace {

class PdbModelsReader final : public TrajectoryReader {
 public:
  explicit PdbModelsReader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open trajectory: " + std::strerror(errno));
    std::string line;
    uint64_t offset = 0;
    uint64_t open_at = 0;  // where the open MODEL block starts
    bool open = false;
    while (std::getline(in, line)) {
      const uint64_t next = offset + line.size() + (in.eof() ? 0 : 1);
      if (line.compare(0, 6, "MODEL ") == 0 || line == "MODEL") {
        if (open) blocks_.push_back({open_at, offset});  // MODEL without ENDMDL
        open_at = next;
        open = true;
      } else if (line.compare(0, 6, "ENDMDL") == 0) {
        if (!open) throw InputError(path + ": ENDMDL at byte " + std::to_string(offset) + " without MODEL");
        blocks_.push_back({open_at, offset});
        open = false;
      }
      offset = next;
    }
    if (open) {
      blocks_.push_back({open_at, offset});
      warning_ = "the last MODEL has no ENDMDL (read to the end of the file)";
    }
    if (blocks_.empty()) blocks_.push_back({0, offset});  // no MODEL records: one frame
    TrajectoryFrame first;
    read_block(0, &first);
    atoms_ = first.position_A.size();
  }

  const std::string& path() const override { return path_; }
  const char* format() const override { return "pdb"; }
  size_t atom_count() const override { return atoms_; }
  size_t frame_count() const override { return blocks_.size(); }
  const std::string& warning() const override { return warning_; }

  void read_frame(size_t k, TrajectoryFrame* out) override {
    if (k >= blocks_.size())
      throw InputError(path_ + ": frame " + std::to_string(k) + " requested; the file has " +
                       std::to_string(blocks_.size()) + " models");
    read_block(k, out);
    if (out->position_A.size() != atoms_)
      throw InputError(path_ + ": frame " + std::to_string(k) + " (model " + std::to_string(k + 1) + ") has " +
                       std::to_string(out->position_A.size()) + " atoms, the first model " + std::to_string(atoms_));
  }

 private:
  void read_block(size_t k, TrajectoryFrame* out) const {
    const auto [begin, end] = blocks_[k];
    std::string text(size_t(end - begin), '\0');
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path_.c_str(), "rb"), &std::fclose);
    if (!f || std::fseek(f.get(), long(begin), SEEK_SET) != 0 ||
        std::fread(text.data(), 1, text.size(), f.get()) != text.size())
      throw InputError(path_ + ": frame " + std::to_string(k) + " at byte " + std::to_string(begin) +
                       ": cannot be read (the file changed or is unreadable)");
    const Structure s = load_structure_from_memory(text, path_ + " model " + std::to_string(k + 1));
    out->position_A = s.position;
    out->time_ps.reset();
    out->step.reset();
    out->box.reset();
  }

  std::string path_;
  std::vector<std::pair<uint64_t, uint64_t>> blocks_;  // byte ranges of the models' records
  size_t atoms_ = 0;
  std::string warning_;
};

}  // namespace

std::unique_ptr<TrajectoryReader> open_pdb_models(const std::string& path) {
  return std::make_unique<PdbModelsReader>(path);
}

}  // namespace ocular
