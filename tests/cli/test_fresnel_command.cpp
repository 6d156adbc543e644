// glance fresnel against an independent computation (complex arithmetic written out here), and
// its CSV and JSON read back by parsers.
#include "support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

namespace {
using cd = std::complex<double>;

// Fresnel amplitude coefficients for a complex index, from Snell's law with complex cos θt
// (Born & Wolf §1.5, §14.2): r_s = (cos i − n cos t)/(cos i + n cos t), r_p = (n cos i − cos t)/(n cos i + cos t).
// With a real n past the critical angle cos t is imaginary and |r| = 1: TIR comes out by itself.
std::pair<double, double> reference_sp(double deg, cd n) {
    const double ci = std::cos(deg * std::numbers::pi / 180.0), si = std::sin(deg * std::numbers::pi / 180.0);
    cd ct = std::sqrt(cd(1.0) - (si * si) / (n * n));
    if (ct.imag() < 0) ct = -ct;
    const cd rs = (ci - n * ct) / (ci + n * ct), rp = (n * ci - ct) / (n * ci + ct);
    return {std::norm(rs), std::norm(rp)};
}
double reference(double deg, cd n) {
    const auto [s, p] = reference_sp(deg, n);
    return 0.5 * (s + p);
}

std::vector<std::map<std::string, double>> parse_csv(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::map<std::string, double> row;
        std::size_t i = 0;
        for (std::string v; std::getline(ls, v, ','); ++i) row[header.at(i)] = std::stod(v);
        EXPECT_EQ(i, header.size());
        rows.push_back(row);
    }
    return rows;
}

const char* kAngles = "0,10,30,41.8,41.82,45,56.31,60,75,85,89.9";
} // namespace

TEST(FresnelCommand, ExactAgreesWithComplexReference) {
    for (const char* eta : {"1.5", "1.333", "2.42", "0.6666667"}) {
        const auto r = test::run_glance(std::string("fresnel --model exact --format csv --ior ") + eta + " --angles " + kAngles);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto rows = parse_csv(r.out);
        ASSERT_EQ(rows.size(), 11u);
        for (const auto& row : rows) {
            const auto [s, p] = reference_sp(row.at("angle_deg"), std::stod(eta));
            EXPECT_NEAR(row.at("F_s"), s, 1e-6) << eta << " " << row.at("angle_deg");
            EXPECT_NEAR(row.at("F_p"), p, 1e-6);
            EXPECT_NEAR(row.at("F"), 0.5 * (s + p), 1e-6);
            EXPECT_NEAR(row.at("cos_theta"), std::cos(row.at("angle_deg") * std::numbers::pi / 180), 1e-9);
        }
    }
}

TEST(FresnelCommand, TotalInternalReflectionFromTheDenserSide) {
    const auto r = test::run_glance("fresnel --model exact --ior 0.6666667 --angles 41.9,60,89 --format csv");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const auto& row : parse_csv(r.out)) EXPECT_EQ(row.at("F"), 1.0);
    const auto s = test::run_glance("fresnel --model schlick --ior 0.6666667 --angles 41.9,60 --format csv");
    for (const auto& row : parse_csv(s.out)) EXPECT_EQ(row.at("F"), 1.0) << "Schlick uses the transmitted angle";
}

TEST(FresnelCommand, CookTorranceAndSchlickAgreeWithTheirFormulas) {
    const auto ct = test::run_glance(std::string("fresnel --model cook-torrance --ior 1.5 --format csv --angles ") + kAngles);
    for (const auto& row : parse_csv(ct.out)) EXPECT_NEAR(row.at("F"), reference(row.at("angle_deg"), 1.5), 1e-6);
    const auto sc = test::run_glance(std::string("fresnel --model schlick --f0 0.04 --f90 0.8 --format csv --angles ") + kAngles);
    for (const auto& row : parse_csv(sc.out)) {
        const double c = row.at("cos_theta");
        EXPECT_NEAR(row.at("F"), 0.04 + (0.8 - 0.04) * std::pow(1 - c, 5), 1e-6);
    }
}

TEST(FresnelCommand, ConductorAgreesWithComplexReference) {
    const auto r = test::run_glance(std::string("fresnel --model conductor --ior 0.35 --k 2.714 --format json --angles ") + kAngles);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["model"], "conductor");
    ASSERT_EQ(j["rows"].size(), 11u);
    for (const auto& row : j["rows"]) {
        const auto [s, p] = reference_sp(row["angle_deg"].get<double>(), cd(0.35, 2.714));
        EXPECT_NEAR(row["F"].get<double>(), 0.5 * (s + p), 1e-6);
        EXPECT_NEAR(row["F_s"].get<double>(), s, 1e-6);
        EXPECT_NEAR(row["F_p"].get<double>(), p, 1e-6);
    }
    // A named conductor gives one column per channel.
    const auto g = test::run_glance("fresnel --material gold --angles 0,60 --format json");
    ASSERT_EQ(g.status, 0) << g.err;
    const auto gj = nlohmann::json::parse(g.out);
    EXPECT_NEAR(gj["rows"][0]["F_r"].get<double>(), reference(0, cd(0.168, 3.138)), 1e-6);
    EXPECT_NEAR(gj["rows"][1]["F_b"].get<double>(), reference(60, cd(1.508, 1.879)), 1e-6);
}

TEST(FresnelCommand, StepsAndTableFormat) {
    const auto r = test::run_glance("fresnel --steps 90 --format csv --material water");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parse_csv(r.out);
    ASSERT_EQ(rows.size(), 91u);
    EXPECT_NEAR(rows[90].at("angle_deg"), 90.0, 1e-12);
    EXPECT_NEAR(rows[0].at("F"), std::pow(0.333 / 2.333, 2), 1e-6);
    const auto t = test::run_glance("fresnel");
    EXPECT_EQ(t.status, 0);
    EXPECT_NE(t.out.find("angle_deg"), std::string::npos);
}

TEST(FresnelCommand, SchlickErrorTableMatchesTheReferenceNumbers) {
    const auto r = test::run_glance("fresnel --schlick-error --material glass,water --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["rows"][0]["max_abs_error"].get<double>(), 0.0357, 5e-4); // glass: +0.0357 at 85.0° by the exact closed forms
    EXPECT_NEAR(j["rows"][0]["at_deg"].get<double>(), 85.0, 0.1);
    EXPECT_NEAR(j["rows"][0]["max_rel_error"].get<double>(), -0.232, 2e-3);
    EXPECT_NEAR(j["rows"][1]["max_abs_error"].get<double>(), 0.0592, 5e-4);
}

TEST(FresnelCommandBadInput, Errors) {
    test::ScratchDir d;
    const std::pair<const char*, const char*> cases[] = {
        {"--model fancy", "--model"},        {"--ior 0", "--ior"},
        {"--ior -1.5", "--ior"},             {"--f0 1.2", "--f0"},
        {"--f0 -0.1", "--f0"},               {"--material unobtainium", "gold"},
        {"--angles 10,abc", "--angles"},     {"--angles 95", "--angles"},
        {"--angles ,", "--angles"},          {"--angles 10,", "--angles"},
        {"--steps 0", "--steps"},            {"--angles 10 --steps 4", "--steps"},
        {"--format xml", "--format"},        {"--model exact --f90 0.5", "--f90"},
        {"--model conductor --k -1", "--k"}, {"--model cook-torrance --material gold", "cook-torrance"},
        {"--ior 1.5 --f0 0.04", "--f0"},     {"--model conductor --f0 0.5", "--f0"},
    };
    for (const auto& [args, mention] : cases) {
        const auto r = test::run_glance(std::string("fresnel ") + args);
        EXPECT_EQ(r.status, 1) << args;
        EXPECT_EQ(r.err.rfind("glance: error: ", 0), 0u) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(mention), std::string::npos) << args << ": " << r.err;
    }
    const auto w = test::run_glance("fresnel -o '" + d / "no/dir/f.csv" + "'");
    EXPECT_EQ(w.status, 1);
    EXPECT_EQ(d.file_count(), 0u);
}

TEST(FresnelCommand, SchlickErrorReportsTheFittedF82TintForMetals) {
    const auto r = test::run_glance("fresnel --schlick-error --material glass,aluminium --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["rows"].size(), 4u);
    EXPECT_TRUE(j["rows"][0]["f82_tint"].is_null()) << "F82-tint is for metals";
    for (int i = 1; i <= 3; ++i) {
        const auto& row = j["rows"][i];
        const double tint = row["f82_tint"].get<double>();
        EXPECT_GT(tint, 0.8);
        EXPECT_LE(tint, 1.0);
        EXPECT_LT(std::abs(row["f82_max_abs_error"].get<double>()), std::abs(row["max_abs_error"].get<double>()) / 2.0) << i;
    }
    // The fit the table reports is the one --blend f82-tint and --model f82-tint use.
    const auto t = test::run_glance("fresnel --model f82-tint --material aluminium --angles 0,81.7868 --format json");
    ASSERT_EQ(t.status, 0) << t.err;
    const auto f = nlohmann::json::parse(t.out);
    EXPECT_NEAR(f["rows"][0]["F_r"].get<double>(), j["rows"][1]["F0"].get<double>(), 1e-9);
}

TEST(FresnelCommand, ADoesNotApplyRefusalIsWordedOnceForEveryCommand) {
    // glance::check_applies: render's --blend and fresnel's --model say the same thing.
    const auto problem = [](const std::string& args, const std::string& flag) {
        const auto r = test::run_glance(args);
        EXPECT_EQ(r.status, 1) << args;
        const std::size_t at = r.err.find(flag + ": ");
        return at == std::string::npos ? r.err : r.err.substr(at + flag.size() + 2);
    };
    EXPECT_EQ(problem("fresnel --model cook-torrance --material gold", "--model"),
              problem("render sphere --blend cook-torrance --material gold -q -o x.png", "--blend"));
    EXPECT_EQ(problem("fresnel --model cook-torrance --ior 0.2 --k 3", "--model"),
              problem("render sphere --blend cook-torrance --material silver -q -o x.png", "--blend"));
    EXPECT_NE(problem("fresnel --model cook-torrance --ior 0.2 --k 3", "--model").find("is for dielectrics"), std::string::npos);
    // (fresnel makes a conductor of a bare index for the conductor models, so f82-tint is not refused there.)
}
