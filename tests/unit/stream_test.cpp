#include <capnp/message.h>
#include <capnp/serialize.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <thread>

#include "alta/error.h"
#include "alta/filter/clip.h"
#include "alta/stream/reader.h"
#include "alta/stream/sink.h"
#include "alta/stream/writer.h"
#include "format/alta.capnp.h"
#include "test_util.h"

namespace alta::stream {
namespace {

using test::TempFile;

Header rgb_header() {
  Header h;
  h.parametrization = param::Parametrization::kRusinThTdPd;
  h.dim_in = 3;
  h.output_kind = param::OutputKind::kRgb;
  h.units = param::Units::kPerSteradian;
  h.dim_out = 3;
  h.metadata = {{"SAMPLE", "\"x\""}, {"#", "a comment"}};
  h.history = {"alta-read-merl x.binary"};
  return h;
}

SampleBlock ramp(std::size_t n, const Header& h) {
  SampleBlock b(h.dim_in, h.dim_out, h.has_bounds());
  std::vector<double> in(static_cast<std::size_t>(h.dim_in)),
      val(static_cast<std::size_t>(h.dim_out));
  std::vector<double> lo(val.size()), up(val.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < in.size(); ++k)
      in[k] = static_cast<double>(i) + 0.125 * static_cast<double>(k);
    for (std::size_t c = 0; c < val.size(); ++c) {
      val[c] = 1.0 / (1.0 + static_cast<double>(i + c));
      lo[c] = val[c] - 0.5;
      up[c] = val[c] + 0.25;
    }
    b.push_back(in.data(), val.data(), lo.data(), up.data());
  }
  return b;
}

// Writes the datasets, the last one finished unless finish_last is false,
// and then the Close frame unless close is false (or the last is unfinished).
void write_stream(const TempFile& f, const std::vector<std::pair<Header, SampleBlock>>& sets,
                  bool finish_last = true, bool close = true) {
  int fd = f.open_for_writing();
  ASSERT_GE(fd, 0);
  {
    StreamWriter w(fd);
    for (std::size_t d = 0; d < sets.size(); ++d) {
      w.begin(sets[d].first);
      w.append(sets[d].second.view());
      if (finish_last || d + 1 < sets.size()) w.finish();
    }
    if (finish_last && close) w.close();
  }
  ::close(fd);
}

std::vector<SampleCollector::Dataset> read_all(const std::string& path) {
  StreamReader r(path);
  SampleCollector c;
  copy_datasets(r, c);
  return std::move(c.datasets());
}

TEST(Stream, RoundTripsHeaderAndSamplesAcrossChunks) {
  TempFile f;
  Header h = rgb_header();
  const std::size_t n = kChunkSamples * 2 + 17;  // three chunks, the last partial
  SampleBlock b = ramp(n, h);
  write_stream(f, {{h, b}});
  auto sets = read_all(f.path());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].header, h);
  EXPECT_EQ(sets[0].samples.inputs(), b.inputs());
  EXPECT_EQ(sets[0].samples.values(), b.values());
}

// A Text may hold NUL bytes, which the reader keeps: the writer writes them
// too, rather than ending the text at the first (a fuzzing finding).
TEST(Stream, WritesTextWithNulBytesWhole) {
  TempFile f;
  Header h = rgb_header();
  h.metadata.push_back({std::string("k\0y", 3), std::string("a\0b\0", 4)});
  h.history.push_back(std::string("alta-x\0--flag", 13));
  write_stream(f, {{h, ramp(2, h)}});
  auto sets = read_all(f.path());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].header, h);
}

TEST(Stream, CarriesBoundsAndSeveralDatasets) {
  TempFile f;
  Header h1 = rgb_header();
  h1.confidence = Confidence::kAsymmetric;
  Header h2 = rgb_header();
  h2.parametrization = param::Parametrization::kUnknownInput;
  h2.dim_in = 1;
  h2.dim_out = 1;
  h2.output_kind = param::OutputKind::kUnspecified;
  h2.units = param::Units::kUnspecified;
  h2.sample_count = 5;
  auto b1 = ramp(10, h1), b2 = ramp(5, h2);
  write_stream(f, {{h1, b1}, {h2, b2}});
  auto sets = read_all(f.path());
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].header, h1);
  EXPECT_EQ(sets[0].samples.lower(), b1.lower());
  EXPECT_EQ(sets[0].samples.upper(), b1.upper());
  EXPECT_EQ(sets[1].header, h2);
  EXPECT_EQ(sets[1].samples.values(), b2.values());
}

TEST(Stream, ReadsFromAPipeThroughOneBuffer) {
  TempFile f;
  Header h = rgb_header();
  auto b = ramp(kChunkSamples + 3, h);
  write_stream(f, {{h, b}, {h, b}});
  const std::string bytes = f.read();
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::thread feeder([&] {
    std::size_t done = 0;
    while (done < bytes.size()) {
      // Odd-sized writes, so frames straddle the reader's reads.
      auto n =
          ::write(fds[1], bytes.data() + done, std::min<std::size_t>(4093, bytes.size() - done));
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::close(fds[1]);
  });
  int saved = ::dup(0);
  ::dup2(fds[0], 0);
  ::close(fds[0]);
  std::vector<SampleCollector::Dataset> sets;
  EXPECT_NO_THROW(sets = read_all("-"));
  ::dup2(saved, 0);
  ::close(saved);
  feeder.join();
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[1].samples.inputs(), b.inputs());
}

void expect_data_error(const std::string& path, const std::string& fragment) {
  try {
    read_all(path);
    ADD_FAILURE() << "no error; expected one mentioning " << fragment;
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Stream, ReportsAMissingEndAsTruncated) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(100, h)}}, /*finish_last=*/false);
  expect_data_error(f.path(), "truncated stream");
}

TEST(Stream, ReportsACutFrameAsTruncated) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(1000, h)}});
  std::string bytes = f.read();
  f.write(bytes.substr(0, bytes.size() - 100));
  expect_data_error(f.path(), "truncated stream");
}

TEST(Stream, ReportsACountThatDisagrees) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(5, h)}}, true, false);
  // Without the Close, the End frame is the file's last message; its last
  // word is the count.
  std::string bytes = f.read();
  ASSERT_EQ(bytes.substr(bytes.size() - 8), std::string("\x05\0\0\0\0\0\0\0", 8));
  bytes[bytes.size() - 8] = 6;
  f.write(bytes);
  expect_data_error(f.path(), "ends with a count of 6");
}

TEST(Stream, WriterRefusesToFinishShortOfTheAnnouncedCount) {
  TempFile f;
  Header h = rgb_header();
  h.sample_count = 10;
  int fd = f.open_for_writing();
  {
    StreamWriter w(fd);
    w.begin(h);
    w.append(ramp(5, h).view());
    EXPECT_THROW(w.finish(), Error);
  }
  ::close(fd);
  expect_data_error(f.path(), "truncated stream");
}

TEST(Stream, SaysWhatTheInputLooksLikeInstead) {
  TempFile f;
  f.write("#DIM 1 1\n1 2\n");
  expect_data_error(f.path(), "try alta-read-text");
  std::string merl(12, '\0');
  merl[0] = 90;
  merl[4] = 90;
  merl[8] = static_cast<char>(180);
  f.write(merl + std::string(100, '\0'));
  expect_data_error(f.path(), "try alta-read-merl");
  f.write(
      "SAMPLE_NAME Blue Lucite\nNUM_POINTS 1\nVARS theta_i,phi_i,theta_s,phi_s,BRDF\n0,0,0,0,1\n");
  expect_data_error(f.path(), "it looks like an ASTM E1392 text file, try alta-read-astm");
  f.write("");
  expect_data_error(f.path(), "empty");
}

TEST(Stream, RejectsAPlausibleFrameThatIsNotAHeader) {
  // A well-formed Cap'n Proto message whose root is not an alta header.
  TempFile f;
  std::string bytes(16, '\0');
  bytes[4] = 1;  // one segment of one word, all zero: a null root
  f.write(bytes);
  expect_data_error(f.path(), "not an alta stream");
}

// A message's bytes in the stream framing.
std::string bytes_of(capnp::MessageBuilder& m) {
  auto words = capnp::messageToFlatArray(m);
  return std::string(reinterpret_cast<const char*>(words.begin()), words.size() * 8);
}

// A header frame of format major.minor: CARTESIAN, 6 -> 1.
std::string header_frame(std::uint16_t major, std::uint16_t minor) {
  capnp::MallocMessageBuilder m;
  auto hdr = m.initRoot<alta::wire::Frame>().initHeader();
  hdr.setMagic(alta::wire::MAGIC);
  hdr.setFormatMajor(major);
  hdr.setFormatMinor(minor);
  hdr.setParametrization("CARTESIAN");
  hdr.setDimIn(6);
  hdr.setDimOut(1);
  return bytes_of(m);
}

// A frame whose union discriminant is `which`, with nothing in it: a model
// frame (3) or a kind of frame from a newer alta (9).
std::string raw_frame(std::uint16_t which) {
  capnp::MallocMessageBuilder m;
  m.initRoot<alta::wire::Frame>().initEnd();
  std::string bytes = bytes_of(m);
  // Segment table (8 bytes), root pointer (8), then the Frame's data word,
  // whose first 16 bits are the discriminant.
  bytes[16] = static_cast<char>(which & 0xff);
  bytes[17] = static_cast<char>(which >> 8);
  return bytes;
}

std::string close_frame(std::uint64_t datasets, std::uint64_t models) {
  capnp::MallocMessageBuilder m;
  auto close = m.initRoot<alta::wire::Frame>().initClose();
  close.setDatasets(datasets);
  close.setModels(models);
  return bytes_of(m);
}

TEST(Stream, SkipsModelFramesAndUnknownFramesWithAWarning) {
  TempFile f;
  Header h = rgb_header();
  auto b = ramp(10, h);
  write_stream(f, {{h, b}}, true, false);
  const std::string stream = f.read();
  // A model frame first (as in a model file), then between datasets a model
  // frame and a frame of an unknown kind, and the Close. These model frames
  // say format 0.0 (their fields are unset), older than the Close: it does
  // not count them.
  f.write(raw_frame(3) + stream + raw_frame(3) + raw_frame(9) + close_frame(1, 0));
  StreamReader r(f.path());
  std::vector<std::string> warnings;
  r.set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
  SampleCollector c;
  EXPECT_EQ(copy_datasets(r, c), 1);
  EXPECT_EQ(r.models_skipped(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("newer alta"), std::string::npos) << warnings[0];
  EXPECT_EQ(c.datasets()[0].samples.values(), b.values());
}

// A stream ends with the Close frame its writer writes when it succeeds:
// without it, even after complete datasets, the writer failed.
TEST(Stream, AStreamWithoutItsCloseIsTruncated) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(3, h)}, {h, ramp(4, h)}}, true, false);
  expect_data_error(f.path(), "ends after 2 complete datasets without the closing frame");
}

// `cat a b` of two closed streams is one stream of their datasets.
TEST(Stream, ConcatenatedStreamsReadAsOne) {
  TempFile a, b;
  Header h = rgb_header();
  write_stream(a, {{h, ramp(3, h)}});
  write_stream(b, {{h, ramp(5, h)}, {h, ramp(2, h)}});
  a.write(a.read() + b.read());
  const auto sets = read_all(a.path());
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[2].samples.size(), 2u);
}

// A stream of no dataset (a tool that had nothing to write) is its Close.
TEST(Stream, ACloseAloneIsAnEmptyCompleteStream) {
  TempFile f;
  f.write(close_frame(0, 0));
  EXPECT_TRUE(read_all(f.path()).empty());
}

// The Close counts what came before it: a dataset lost or added in between
// is corruption; a Close inside a dataset is a truncation.
TEST(Stream, ACloseThatMiscountsOrCutsADatasetIsRefused) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(3, h)}}, true, false);
  const std::string one = f.read();
  f.write(one + close_frame(2, 0));
  expect_data_error(f.path(), "its closing frame counts 2 datasets and 0 models, but 1 and 0");
  write_stream(f, {{h, ramp(3, h)}}, false);
  f.write(f.read() + close_frame(1, 0));
  expect_data_error(f.path(), "closes inside a dataset");
}

// Bytes after a stream's Close are read as frames, and garbage is refused.
TEST(Stream, GarbageAfterTheCloseIsRefused) {
  TempFile f;
  Header h = rgb_header();
  write_stream(f, {{h, ramp(3, h)}});
  f.write(f.read() + std::string(5, 'x'));
  expect_data_error(f.path(), "ends inside a frame");
  write_stream(f, {{h, ramp(3, h)}});
  f.write(f.read() + std::string(64, '\x7f'));
  expect_data_error(f.path(), "not an alta stream");
}

// Streams of format 1.1 and before have no Close: read as complete, with
// a warning that says what cannot be known.
TEST(Stream, AnOlderStreamWithoutCloseReadsWithAWarning) {
  TempFile f;
  capnp::MallocMessageBuilder e;
  e.initRoot<alta::wire::Frame>().initEnd().setSampleCount(0);
  f.write(header_frame(1, 1) + bytes_of(e));
  StreamReader r(f.path());
  std::vector<std::string> warnings;
  r.set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
  SampleCollector c;
  EXPECT_EQ(copy_datasets(r, c), 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("older than stream format 1.2"), std::string::npos) << warnings[0];
}

TEST(Stream, RejectsANewerMajorVersion) {
  TempFile f;
  f.write(header_frame(alta::wire::FORMAT_MAJOR + 1, 0));
  expect_data_error(f.path(), "upgrade alta");
}

TEST(Stream, MissingFileIsNoInput) {
  try {
    StreamReader r("/nonexistent/file");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::kNoInput);
  }
}

TEST(Clip, KeepsTheInclusiveBoxAndChecksLengths) {
  Header h = rgb_header();
  SampleCollector out;
  filter::ClipOptions box;
  box.max = {2, 1e9, 1e9};
  box.ymin = {0.2, -1, -1};
  filter::ClipFilter clip(box, out);
  clip.begin(h);
  clip.append(ramp(10, h).view());
  clip.finish();
  // x0 = i <= 2 and y0 = 1/(1+i) >= 0.2 (i <= 4): samples 0, 1, 2.
  EXPECT_EQ(clip.kept(), 3u);
  EXPECT_EQ(clip.dropped(), 7u);
  EXPECT_EQ(out.datasets()[0].samples.size(), 3u);

  filter::ClipOptions wrong;
  wrong.min = {0, 0};
  SampleCollector out2;
  filter::ClipFilter bad(wrong, out2);
  EXPECT_THROW(bad.begin(h), UsageError);
}

TEST(Header, ValidatesDimensions) {
  Header h = rgb_header();
  h.dim_in = 2;
  EXPECT_THROW(h.validate(), DataError);
  h = rgb_header();
  h.dim_out = 1;
  EXPECT_THROW(h.validate(), DataError);  // rgb needs 3
  h = rgb_header();
  h.output_kind = param::OutputKind::kSpectral;
  EXPECT_THROW(h.validate(), DataError);  // no wavelengths
  h.wavelengths = {400, 500, 600};
  EXPECT_NO_THROW(h.validate());
}

TEST(Header, WavelengthsArePositiveFiniteNanometres) {
  Header h = rgb_header();
  h.output_kind = param::OutputKind::kSpectral;
  const auto message = [&](double w) -> std::string {
    h.wavelengths = {400, w, 600};
    try {
      h.validate();
    } catch (const DataError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message(std::nan("")),
            "wavelength 2 is nan; a wavelength is a positive, finite number of nanometres");
  EXPECT_EQ(message(-550),
            "wavelength 2 is -550; a wavelength is a positive, finite number of nanometres");
  EXPECT_NE(message(0), "accepted");
  EXPECT_NE(message(HUGE_VAL), "accepted");
  EXPECT_EQ(message(412.5), "accepted");
}

}  // namespace
}  // namespace alta::stream
