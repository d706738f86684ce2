// A resume after a kill in the middle of a flush: the chunk index of one
// series reached the disk, the end of file HDF5 records in the superblock did
// not, so the series' last chunk lies past the stored end of file.  The
// checkpointed rows are all intact, so the resume goes ahead; what it writes
// after the checkpoint must still be exactly what it was given.
//
// The situation is built deliberately, not by a random kill: a Recorder
// writes two series (chunks of 16 rows), a checkpoint is taken at row 40, one
// series is written on to row 81 (its chunk of rows 80-95 is the last thing
// in the file), and the superblock's end-of-file address is then set back to
// that chunk's address, as a kill between the index write and the superblock
// write leaves it.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arisim/io/recorder.hpp"

namespace fs = std::filesystem;

namespace {

std::string tmp(const std::string& name) {
  const fs::path dir = fs::path(ARISIM_BINARY_DIR) / "resume-torn-test-tmp";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* ext : {"", ".partial", ".partial.tmp", ".partial.repair"}) fs::remove(p.string() + ext);
  return p.string();
}

// The value the run writes in column `col` of row `row` of series `s`:
// distinct everywhere, so that any row out of place shows.
double value(int s, long row, int col) { return 1000.0 * s + static_cast<double>(row) + 0.125 * col + 0.5; }

constexpr int kChunk = 16;
constexpr long kCheckpointRows = 40;  // mid-chunk (rows 32-47)
constexpr long kBothRows = 72;        // both series written this far after the checkpoint
constexpr long kLastRows = 81;        // then /g/a alone: its chunk of rows 80-95 is new, at the end of the file
constexpr long kResumedRows = 300;

void append_row(arisim::Recorder& rec, int time_id, int a_id, long k, bool time_too = true) {
  const double t = value(0, k, 0);
  const double a[3] = {value(1, k, 0), value(1, k, 1), value(1, k, 2)};
  if (time_too) rec.append(time_id, &t);
  rec.append(a_id, a);
}

struct ChunkPlace {
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0;
};

ChunkPlace chunk_at(const std::string& file, const char* dataset, hsize_t row) {
  ChunkPlace c;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  hsize_t offset[2] = {row, 0};
  unsigned mask = 0;
  H5Dget_chunk_info_by_coord(d, offset, &mask, &c.addr, &c.size);
  H5Dclose(d);
  H5Fclose(f);
  return c;
}

haddr_t end_of_file(const std::string& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  haddr_t eoa = HADDR_UNDEF;
  H5Fget_eoa(f, &eoa);
  H5Fclose(f);
  return eoa;
}

// Superblock version 0 (what the recorder writes): signature (8 bytes), five
// version bytes, offset and length sizes, a reserved byte, two node Ks (2 each),
// the flags (4), then base address, free-space address, end-of-file address.
constexpr std::streamoff kEoaOffset = 40;

std::uint64_t stored_eoa(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(kEoaOffset);
  std::uint64_t v = 0;
  in.read(reinterpret_cast<char*>(&v), sizeof v);
  return v;
}

void set_stored_eoa(const std::string& file, std::uint64_t eoa) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekp(kEoaOffset);
  io.write(reinterpret_cast<const char*>(&eoa), sizeof eoa);
}

// Rows of `m` (series `s`, `width` columns) that are not what the run wrote.
long wrong_rows(const Eigen::MatrixXd& m, int s, int width) {
  long bad = 0;
  for (long k = 0; k < m.rows(); ++k)
    for (int c = 0; c < width; ++c)
      if (m(k, c) != value(s, k, c)) {
        ++bad;
        break;
      }
  return bad;
}

}  // namespace

TEST(ResumeTorn, AChunkPastTheStoredEndOfFileDoesNotSpoilTheRowsWrittenAfterTheCheckpoint) {
  const std::string out = tmp("torn.h5");
  const std::string work = arisim::working_path(out);
  arisim::RecorderInfo info;
  info.scenario_json = "{}";
  std::vector<arisim::SeriesChecksum> checkpoint;
  {
    arisim::Recorder rec(out, info, kChunk);
    const int t = rec.add_series("/time", 1, "s", "");
    const int a = rec.add_series("/g/a", 3, "m/s^2", "body");
    rec.set_attribute("/g", "note", std::string("kept"));
    for (long k = 0; k < kBothRows; ++k) {
      append_row(rec, t, a, k);
      if (k + 1 == kCheckpointRows) {
        rec.flush();
        checkpoint = rec.checksums();
      }
    }
    rec.flush();
    for (long k = kBothRows; k < kLastRows; ++k) append_row(rec, t, a, k, false);
    rec.flush();
  }  // destroyed unfinished, as a killed run leaves it
  ASSERT_TRUE(fs::exists(work));
  ASSERT_EQ(checkpoint.size(), 2u);

  // the torn flush: /g/a's last chunk is the file's last allocation; move the
  // recorded end of file back to its start
  const ChunkPlace last = chunk_at(work, "/g/a", 80);
  ASSERT_NE(last.addr, HADDR_UNDEF);
  const haddr_t eoa = end_of_file(work);
  ASSERT_EQ(last.addr + last.size, eoa) << "the layout this test relies on changed";
  ASSERT_EQ(stored_eoa(work), eoa) << "not a version 0 superblock";
  set_stored_eoa(work, last.addr);
  ASSERT_EQ(end_of_file(work), last.addr);  // HDF5 opens it, with the chunk past its end

  // repair of the same file (a copy): every series cut to the rows all hold valid, all of them right
  const std::string copy = tmp("torn_copy.h5") + ".partial";
  fs::copy_file(work, copy);
  const arisim::RepairResult rep = arisim::repair_output(copy);
  EXPECT_EQ(rep.rows, kBothRows);
  EXPECT_EQ(wrong_rows(arisim::h5_read_matrix(copy, "/time"), 0, 1), 0);
  EXPECT_EQ(wrong_rows(arisim::h5_read_matrix(copy, "/g/a"), 1, 3), 0);
  EXPECT_EQ(arisim::h5_read_matrix(copy, "/g/a").rows(), kBothRows);

  {  // the resume: the checkpointed rows are intact, so it goes ahead
    arisim::Recorder rec(out, arisim::Recorder::Resume{kCheckpointRows, checkpoint}, kChunk);
    const int t = rec.add_series("/time", 1, "s", "");
    const int a = rec.add_series("/g/a", 3, "m/s^2", "body");
    for (long k = kCheckpointRows; k < kResumedRows; ++k) append_row(rec, t, a, k);
    rec.finish(true, "complete");
  }
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(work));
  EXPECT_FALSE(fs::exists(work + ".tmp"));
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/", "complete").value_or(-1), 1.0);
  const Eigen::MatrixXd time = arisim::h5_read_matrix(out, "/time"), acc = arisim::h5_read_matrix(out, "/g/a");
  ASSERT_EQ(time.rows(), kResumedRows);
  ASSERT_EQ(acc.rows(), kResumedRows);
  // before the fresh copy, the resume cut the killed file in place and 48 rows of
  // /time after the checkpoint (rows 80-127) read as denormals and zeros
  EXPECT_EQ(wrong_rows(time, 0, 1), 0);
  EXPECT_EQ(wrong_rows(acc, 1, 3), 0);
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/g", "note"), "kept");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/g/a", "units"), "m/s^2");
}
