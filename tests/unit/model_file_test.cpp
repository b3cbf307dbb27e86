// Model files read from outside: the JSON form and ALTA's function files.
// Each case here was first an input of a fuzz target (tests/fuzz).
#include "alta/model/model_file.h"

#include <gtest/gtest.h>

#include <string>

#include "alta/error.h"
#include "alta/model/model.h"
#include "test_util.h"

namespace alta::model {
namespace {

Model read_text(const std::string& text, const std::string& name = "m.json") {
  test::TempFile f(name);
  f.write(text);
  return read_model(f.path());
}

std::string error_of(const std::string& text, const std::string& name = "m.json") {
  try {
    read_text(text, name);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

std::string json_with_history(const std::string& entry) {
  return R"({"model": {"channels": 1, "history": [")" + entry +
         R"("], "terms": [{"factors": [{"type": "lambert"}]}]}})";
}

// Cap'n Proto 0.9's decoder reads the hex letters of \u escapes wrongly
// ("\u00e9" as "I"); read_model decodes them itself.
TEST(ModelJson, ReadsUnicodeEscapesAsTheirCharacters) {
  const auto m = read_text(json_with_history(
      R"(caf\u00e9 \u00C9 \u001b \u0000 \ud83d\ude00 \u0022\u005c \\u00e9 \u20AC)"));
  ASSERT_EQ(m.origin().history.size(), 1u);
  EXPECT_EQ(m.origin().history[0], std::string("caf\xc3\xa9 \xc3\x89 \x1b ") + '\0' +
                                       " \xf0\x9f\x98\x80 \"\\ \\u00e9 \xe2\x82\xac");
}

// What alta writes (model_to_json escapes control bytes such as 0x1f as
// \u001f) reads back as it was.
TEST(ModelJson, ReadsBackTheControlBytesItWrites) {
  auto m = Model::parse("lambert", 1);
  m.origin().history = {"a\x1f\x0e\x1b b"};
  test::TempFile f("m.json");
  f.write(model_to_json(m));
  EXPECT_EQ(read_model(f.path()).origin().history, m.origin().history);
}

TEST(ModelJson, RefusesHalfASurrogatePair) {
  EXPECT_NE(error_of(json_with_history(R"(\ud83d)")).find("half of a UTF-16 surrogate pair"),
            std::string::npos);
  EXPECT_NE(error_of(json_with_history(R"(\ude00\ud83d)")).find("surrogate"), std::string::npos);
}

// Words that tell the text formats apart, anywhere in a JSON model, do
// not make it one of them: a model whose history names an ALTA function
// file's "#FUNC " block was taken for a function file.
TEST(ModelJson, IsJsonWhateverItsTextsHold) {
  for (const char* words :
       {"#FUNC nonlinear_function_blinn", "#ALTA FUNC HEADER", "#DIM 6 3", "#FORMAT binary"}) {
    const auto m = read_text("  \n" + json_with_history(words));
    EXPECT_EQ(m.origin().history, (std::vector<std::string>{words}));
  }
}

const char* const kFunctionHeader =
    "#ALTA FUNC HEADER\n#DIM 6 1\n#PARAM_IN CARTESIAN\n#ALTA HEADER END\n\n";

TEST(AltaFunctionFile, ReadsAModel) {
  const auto m = read_text(
      std::string(kFunctionHeader) + "#FUNC nonlinear_function_blinn\nKs 0.5\nN 20\n", "f.brdf");
  EXPECT_EQ(m.expression(), "blinn");
  EXPECT_EQ(m.parameter("n").values, (std::vector<double>{20}));
}

// A model file refuses parameters that are not finite; a function file
// refuses them too, rather than give a model that cannot be written back.
TEST(AltaFunctionFile, RefusesParametersThatAreNotFinite) {
  for (const char* value : {"nan", "inf", "-inf"}) {
    const auto what = error_of(
        std::string(kFunctionHeader) + "#FUNC nonlinear_function_blinn\nKs 0.5\nN " + value + "\n",
        "f.brdf");
    EXPECT_NE(what.find("line 8: '" + std::string(value) + "' is not a finite number"),
              std::string::npos)
        << what;
  }
}

TEST(AltaFunctionFile, RefusesMoreChannelsThanAModelHas) {
  const auto what = error_of(
      "#ALTA FUNC HEADER\n#DIM 6 5000\n#FUNC nonlinear_function_diffuse\nkd 1\n", "f.brdf");
  EXPECT_NE(what.find("a model needs 1 to 4096 channels, not 5000"), std::string::npos) << what;
}

// ALTA's rational functions: a box, term counts, rows of exponents and a
// coefficient, channel after channel. p = 1 + 2 t, q = 1 + t^2 of t = 2 ((u
// - 1) / (3 - 1) - 0.5) = u - 2 on [1, 3]; channel 2 is twice channel 1.
std::string rational_file(const std::string& cmd, const std::string& body) {
  return "#ALTA FUNC HEADER\n#CMD " + cmd +
         "\n#DIM 1 2\n#PARAM_IN UNKNOWN_INPUT\n#ALTA HEADER END\n\n#FUNC rational_function\n" +
         body;
}
const char* const kRationalBody =
    "#MIN 1\n#MAX 3\n#NP 2\n#NQ 3\n0 1\n1 2\n0 1\n1 0\n2 1\n0 2\n1 4\n0 1\n1 0\n2 1\n";

TEST(AltaFunctionFile, ReadsARationalFunction) {
  for (const char* basis : {"", "--func rational_function_legendre",
                            "--func /usr/lib/alta/plugins/librational_function_chebychev.so"}) {
    const auto m = read_text(rational_file(basis, kRationalBody), "r.brdf");
    ASSERT_NE(m.rational(), nullptr) << basis;
    const auto& f = m.rational()->function;
    EXPECT_EQ(f.numerator_terms(), 2);
    EXPECT_EQ(f.denominator_terms(), 3);
    const double u = 2.5, t = u - 2;
    double out[2];
    f.evaluate(&u, out);
    // t^2 is T_2 = 2 t^2 - 1 for Chebyshev, P_2 = (3 t^2 - 1) / 2 for Legendre.
    const double t2 = std::string(basis).find("chebychev") != std::string::npos ? 2 * t * t - 1
                      : std::string(basis).find("legendre") != std::string::npos
                          ? (3 * t * t - 1) / 2
                          : t * t;
    EXPECT_DOUBLE_EQ(out[0], (1 + 2 * t) / (1 + t2)) << basis;
    EXPECT_DOUBLE_EQ(out[1], (2 + 4 * t) / (1 + t2)) << basis;
  }
}

TEST(AltaFunctionFile, RefusesRationalFunctionsItCannotRead) {
  const auto refusal = [](const std::string& cmd, const std::string& body) {
    return error_of(rational_file(cmd, body), "r.brdf");
  };
  EXPECT_NE(refusal("--func rational_function_cosine", kRationalBody)
                .find("ALTA's 'rational_function_cosine', a rational function of a basis alta "
                      "does not have"),
            std::string::npos);
  EXPECT_NE(refusal("", "#MIN 1\n#NP 2\n#NQ 3\n").find("needs #MIN and #MAX of 1 numbers each"),
            std::string::npos);
  EXPECT_NE(refusal("", "#MIN 1\n#MAX 3\n#NP 2\n#NQ 3\n0 1\n1 2\n")
                .find("has 2 rows; 2 channels of 2 + 3 terms make 10"),
            std::string::npos);
  std::string swapped = kRationalBody;  // the numerator's terms in another order
  swapped.replace(swapped.find("0 1\n1 2\n"), 8, "1 2\n0 1\n");
  EXPECT_NE(refusal("", swapped)
                .find("line 12: term 1 of the numerator has other exponents than "
                      "ALTA's order gives it (0)"),
            std::string::npos)
      << refusal("", swapped);
  EXPECT_NE(refusal("", std::string(kRationalBody) + "\n#NP 4\n").find("differs from an earlier"),
            std::string::npos);
  EXPECT_NE(refusal("", "#MIN 1\n#MAX 3\n#NP 1\n#NQ 1\n0 nan\n0 1\n0 1\n0 1\n")
                .find("holds a value that is not a number"),
            std::string::npos);
  EXPECT_NE(refusal("", "#MIN 3\n#MAX 3\n#NP 1\n#NQ 1\n0 1\n0 1\n0 1\n0 1\n"), "no error");
  EXPECT_NE(error_of(rational_file("", kRationalBody) + "#FUNC nonlinear_function_diffuse\nkd 1\n",
                     "r.brdf")
                .find("a rational_function block is the whole of a model"),
            std::string::npos);
}

}  // namespace
}  // namespace alta::model

namespace alta::model {
namespace {

// A spectral model keeps the wavelengths of the data it was fitted to, in
// both forms, and gives them back to the streams it is evaluated to.
TEST(ModelWavelengths, RoundTripThroughBothFormsAndReachTheEvaluation) {
  auto m = Model::parse("lambert", 3);
  m.origin().output_kind = param::OutputKind::kSpectral;
  m.origin().wavelengths = {400, 412.5, 700};
  test::TempFile bin("m.model"), json("m.json");
  const int fd = bin.open_for_writing();
  write_model(m, fd);
  ::close(fd);
  json.write(model_to_json(m));
  for (const auto* f : {&bin, &json}) {
    const Model back = read_model(f->path());
    EXPECT_EQ(back.origin().wavelengths, m.origin().wavelengths) << f->path();
    EXPECT_EQ(back.origin().output_kind, param::OutputKind::kSpectral);
  }
  // Without wavelengths a model's JSON says nothing of them.
  EXPECT_EQ(model_to_json(Model::parse("lambert", 1)).find("wavelengths"), std::string::npos);
}

TEST(ModelWavelengths, OnePerChannelOfASpectralModelOrNone) {
  const auto json = [](const std::string& kind, const std::string& waves) {
    return R"({"model": {"channels": 2, "outputKind": ")" + kind + R"(", "wavelengths": [)" +
           waves + R"(], "terms": [{"factors": [{"type": "lambert"}]}]}})";
  };
  EXPECT_EQ(read_text(json("spectral", "500, 600")).origin().wavelengths,
            (std::vector<double>{500, 600}));
  EXPECT_NE(error_of(json("spectral", "500"))
                .find("1 wavelengths; a spectral model has one per "
                      "channel (2)"),
            std::string::npos);
  EXPECT_NE(error_of(json("rgb", "500, 600")).find("wavelengths"), std::string::npos);
  EXPECT_NE(error_of(json("spectral", "500, -600")).find("wavelength -600 is not a positive"),
            std::string::npos);
}

}  // namespace
}  // namespace alta::model
