// `elaston analyze` on contacts from anywhere: what it reads and writes, the damaged files it refuses
// (naming the line and the column), the project's own files it accepts, and too few contacts for a fit.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "app_test_support.h"
#include "elaston/text/numbers.h"
#include "pipeline/files.h"

using namespace elaston::pipeline;
using elaston::testing::kSmallStudy;
using elaston::testing::Result;
using elaston::testing::run;
using elaston::testing::TempDir;
namespace fs = std::filesystem;

TEST(Cli, AnalyzeReadsContactsFromAnywhere) {
  TempDir d("analyze");
  const Result q =
      run("run --preset quick --set outputs.figures=false --set outputs.image3d=false "
          "--set outputs.network=false --out " +
          (d / "q") + " --quiet");
  ASSERT_EQ(q.status, 0) << q.output;
  const std::string contacts = d / "q/samples/p02_s00/elastons.csv";
  EXPECT_FALSE(fileExists(d / "q/samples/p02_s00/network.vtkhdf")) << "outputs.network = false";
  Result r = run("analyze " + contacts + " --kn 1e4 --bootstrap 0 --out " + (d / "a"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("wall contacts left out"), std::string::npos) << r.output;
  const CsvTable fits = parseCsv(readFile(d / "a/fits.csv"), "fits.csv");
  EXPECT_GT(fits.rows.size(), 8u);
  EXPECT_TRUE(fileExists(d / "a/analysis.json"));
  EXPECT_TRUE(fileExists(d / "a/figures/force_linlin.png"));
  // A force-only file from another code (LAMMPS-like) with --kn.
  std::string text = "# from elsewhere\nid1,id2,force\n";
  const CsvTable el = parseCsv(readFile(contacts), "el");
  for (auto& row : el.rows)
    text += row[0] + "," + row[1] + "," + row[static_cast<std::size_t>(el.column("force"))] + "\n";
  writeFileAtomic(d / "forces.csv", text);
  r = run("analyze " + (d / "forces.csv") + " --kn 1e4 --bootstrap 0 --out " + (d / "b"));
  ASSERT_EQ(r.status, 0) << r.output;
  // Bad input, each refused with what is wrong named: no usable column; a negative force (row named);
  // energies needed without --kn; a bad --kn; overlaps only without --kn (the conversion that needs it);
  // a header and no rows; blank-separated columns (a LAMMPS dump); a binary file (a state.h5 given by
  // mistake).
  writeFileAtomic(d / "bad1.csv", "x,y\n1,2\n");
  writeFileAtomic(d / "bad2.csv", "force\n1\n-2\n");
  writeFileAtomic(d / "ov.csv", "overlap\n0.001\n");
  writeFileAtomic(d / "empty.csv", "force\n");
  writeFileAtomic(d / "blanks.csv", "id1 id2 force\n1 2 0.5\n");
  // The file's content refused: exit 1; the command line's own mistake (--kn): exit 2.
  const struct {
    std::string args, expect;
    int status;
  } refused[] = {
      {(d / "bad1.csv") + " --kn 1e4", "force, energy or overlap", 1},
      {(d / "bad2.csv") + " --kn 1e4", "bad2.csv: line 3, column 1 (force) = '-2': a negative force", 1},
      {d / "forces.csv", "--kn", 1},
      {(d / "forces.csv") + " --kn -1", "(0, inf)", 2},
      {(d / "forces.csv") + " --kn abc", "--kn abc is not a number", 2},
      {d / "ov.csv", "E = Kn overlap^2 / 2", 1},
      {(d / "empty.csv") + " --kn 1e4", "empty.csv: no contacts", 1},
      {(d / "blanks.csv") + " --kn 1e4", "separated by blanks: accepted comma-separated", 1},
      {(d / "q/samples/p02_s00/state.h5") + " --kn 1e4", "binary file (HDF5)", 1}};
  for (const auto& c : refused) {
    r = run("analyze " + c.args + " --out " + (d / "c"));
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(d / "c")) << "refused input writes nothing";
  // The report is HTML: the fits' texts (which name <F>) are escaped.
  const std::string html = readFile(d / "a/report.html");
  EXPECT_EQ(html.find("<F>"), std::string::npos);
  EXPECT_NE(html.find("The letter's procedure"), std::string::npos);
  // The paragraph that opens with `opening` ("" if there is none).
  auto paragraph = [&](const std::string& opening) {
    const auto at = html.find(opening);
    return at == std::string::npos ? std::string() : html.substr(at, html.find("</p>", at) - at);
  };
  // Both laws, weighted and unweighted (the highest R^2 each reaches), beside the letter's numbers.
  const std::string letterLine = paragraph("<p>The letter's procedure");
  ASSERT_FALSE(letterLine.empty());
  EXPECT_NE(letterLine.find("; MB R<sup>2</sup> = "), std::string::npos) << letterLine;
  EXPECT_NE(letterLine.find("Unweighted (every bin alike"), std::string::npos) << letterLine;
  EXPECT_NE(letterLine.find("R<sup>2</sup> = 0.999"), std::string::npos) << letterLine;
  // The tail fit as withError gives it, once (the force comparison's own tail sentence is left out).
  EXPECT_EQ(html.find("Tail (apart from the table"), std::string::npos);
  const std::string tailLine = paragraph("<p>Tail above f = ");
  ASSERT_FALSE(tailLine.empty());
  EXPECT_NE(tailLine.find("alpha = "), std::string::npos) << tailLine;
  EXPECT_NE(tailLine.find("&plusmn;"), std::string::npos) << tailLine;
  EXPECT_EQ(tailLine.find("+-"), std::string::npos) << tailLine;
  // With replicas, the report gives the bootstrap's p-values and how many replicas they rest on.
  r = run("analyze " + contacts + " --kn 1e4 --bootstrap 5 --out " + (d / "a5"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string html5 = readFile(d / "a5/report.html");
  EXPECT_NE(html5.find("Parametric-bootstrap goodness of fit"), std::string::npos);
  EXPECT_NE(html5.find("(5 replicas)"), std::string::npos);
}

TEST(Cli, AnalyzeRefusesDamagedContactsNamingLineAndColumn) {
  TempDir d("damaged");
  // 12 good rows (E = 1/2 Kn overlap^2 with Kn = 100), then the bad row at line 15.
  std::string good = "# contacts\nid1,id2,overlap,force,energy\n";
  for (int i = 1; i <= 12; ++i) {
    const double ov = 0.001 * i;
    good += std::to_string(i) + "," + std::to_string(i + 1) + "," + elaston::text::exact(ov) + "," +
            elaston::text::exact(100 * ov) + "," + elaston::text::exact(0.5 * 100 * ov * ov) + "\n";
  }
  writeFileAtomic(d / "good.csv", good);
  Result r = run("analyze " + (d / "good.csv") + " --kn 100 --bootstrap 0 --out " + (d / "ok"));
  EXPECT_EQ(r.status, 0) << r.output;
  const struct {
    std::string row, expect;
  } cases[] = {
      {"1,2,-0.001,0.1,5e-5", "line 15, column 3 (overlap) = '-0.001': a negative overlap"},
      {"1,2,nan,0.1,5e-5", "line 15, column 3 (overlap) = 'nan': a non-finite overlap"},
      {"1,2,0.001,inf,5e-5", "line 15, column 4 (force) = 'inf': a non-finite force"},
      {"1,2,0,-0.1,0", "line 15, column 4 (force) = '-0.1': a negative force"},
      {"1,2,0.001,0.1,-5e-5", "line 15, column 5 (energy) = '-5e-5': a negative energy"},
      {"1,2,0.001,0.1,-inf", "line 15, column 5 (energy) = '-inf': a non-finite energy"},
      {"1,2,0.001,0.1,0.5e-4x", "line 15, column 5 (energy) = '0.5e-4x' is not a number"},
      {"1,2,0.001,0.1,5,0e-5", "line 15 has 6 cells"},
      {"x,2,0.001,0.1,5e-5", "line 15, column 1 (id1) = 'x' is not an integer"},
      // 1/2 Kn overlap^2 = 5e-5: 1e-4 (twice) and 5.01e-5 (0.2% off) disagree; 5.004e-5 (0.08%) passes.
      {"1,2,0.001,0.1,1e-4",
       "line 15, column 5 (energy) = '1e-4' disagrees with 1/2 Kn overlap^2 = 5.0000000000000002e-05 (Kn = "
       "100, overlap = 0.001) by more than the relative tolerance 0.001"},
      {"1,2,0.001,0.1,5.01e-5", "line 15, column 5 (energy) = '5.01e-5' disagrees with 1/2 Kn overlap^2"},
      {"1,2,0.001,0.1,4.99e-5", "line 15, column 5 (energy) = '4.99e-5' disagrees with 1/2 Kn overlap^2"},
  };
  for (const auto& c : cases) {
    writeFileAtomic(d / "bad.csv", good + c.row + "\n");
    r = run("analyze " + (d / "bad.csv") + " --kn 100 --bootstrap 0 --out " + (d / "no"));
    EXPECT_EQ(r.status, 1) << c.row << "\n" << r.output;
    EXPECT_NE(r.output.find("bad.csv: " + c.expect), std::string::npos) << c.row << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(d / "no")) << "a refused file writes nothing";
  // Finite cells whose derived force or energy overflows a double are refused too, naming the cell.
  writeFileAtomic(d / "huge-force.csv", "id1,id2,force\n1,2,0.5\n3,4,1e200\n");
  r = run("analyze " + (d / "huge-force.csv") + " --kn 100 --bootstrap 0 --out " + (d / "no"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(
      r.output.find("huge-force.csv: line 3, column 3 (force) = '1e200' gives an energy E = F^2 / (2 Kn) "
                    "beyond the range of a double (Kn = 100)"),
      std::string::npos)
      << r.output;
  writeFileAtomic(d / "huge-overlap.csv", "id1,id2,overlap\n1,2,1e307\n3,4,0.001\n");
  r = run("analyze " + (d / "huge-overlap.csv") + " --kn 100 --bootstrap 0 --out " + (d / "no"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(
      r.output.find("line 2, column 3 (overlap) = '1e307' gives a force F = Kn overlap beyond the range"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "no")) << "a refused file writes nothing";
  writeFileAtomic(d / "close.csv", good + "1,2,0.001,0.1,5.004e-5\n");
  r = run("analyze " + (d / "close.csv") + " --kn 100 --bootstrap 0 --out " + (d / "close"));
  EXPECT_EQ(r.status, 0) << r.output;
  // A wrong Kn is found by the same check; without Kn there is nothing to check the energies against.
  r = run("analyze " + (d / "good.csv") + " --kn 50 --bootstrap 0 --out " + (d / "no"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("line 3, column 5 (energy)"), std::string::npos) << r.output;
  r = run("analyze " + (d / "good.csv") + " --bootstrap 0 --out " + (d / "nokn"));
  EXPECT_EQ(r.status, 0) << r.output;
}

// The project's own contacts pass the energy check: a frictional sample's energies hold the tangential
// spring's too (E >= 1/2 Kn overlap^2 where the tangential force is nonzero), its wall contacts their own
// stiffness (material.wallKn, not checked against Kn).
TEST(Cli, AnalyzeAcceptsTheProjectsOwnFrictionalContacts) {
  TempDir d("ownfriction");
  Result r = run("run --preset paper" + kSmallStudy +
                 " --set sweep.samples=1 --set material.mu=0.5 --set material.wallKn=2e4 --out " + (d / "s"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string el = d / "s/samples/p00_s00/elastons.csv";
  const CsvTable t = parseCsv(readFile(el), "elastons.csv");
  std::size_t tangential = 0;
  for (auto& row : t.rows)
    tangential += std::stod(row[static_cast<std::size_t>(t.column("tangential_force"))]) > 0;
  EXPECT_GT(tangential, 0u) << "a frictional packing";
  r = run("analyze " + el + " --kn 1e4 --bootstrap 0 --include-walls --out " + (d / "a"));
  EXPECT_EQ(r.status, 0) << r.output;
  // A Kn too large for them is refused (their energies fall short of 1/2 Kn overlap^2).
  r = run("analyze " + el + " --kn 2e4 --bootstrap 0 --out " + (d / "b"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("column 6 (energy)"), std::string::npos) << r.output;
}

// Too few contacts for a fit: nothing says a law is preferred, anywhere; the console, fits.csv, the
// report and analysis.json say what was not fitted and why.
TEST(Cli, AnalyzeWithTooFewContactsPrefersNoLaw) {
  TempDir d("few");
  writeFileAtomic(d / "two.csv", "force,energy\n1,0.5\n2,2\n");
  const Result r = run("analyze " + (d / "two.csv") + " --kn 1 --out " + (d / "a"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("preferred energy law"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 contacts with E > 0: no law fitted, so none is preferred"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("at least 10"), std::string::npos) << r.output;
  const std::string html = readFile(d / "a/report.html");
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("preferred"), count("none is preferred")) << html;
  EXPECT_NE(html.find("no law fitted"), std::string::npos) << html;
  const std::string json = readFile(d / "a/analysis.json");
  EXPECT_NE(json.find("\"fitted\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"best_energy_law_aicc\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"not_fitted\": \"no law fitted"), std::string::npos) << json;
  // fits.csv: one row per law not fitted, ok = 0, the reason in its note.
  const CsvTable fits = parseCsv(readFile(d / "a/fits.csv"), "fits.csv");
  std::set<std::string> models;
  for (auto& row : fits.rows) {
    auto col = [&](const char* c) { return row[static_cast<std::size_t>(fits.column(c))]; };
    EXPECT_EQ(col("ok"), "0") << col("model");
    EXPECT_NE(col("note").find("at least"), std::string::npos) << col("model") << ": " << col("note");
    if (col("variable") == "energy") models.insert(col("model"));
  }
  EXPECT_EQ(models, (std::set<std::string>{"BoseEinstein", "MaxwellBoltzmann", "Gamma"}));
}

// Numbers on the command line in C notation whatever the locale: under a German locale (decimal comma)
// --kn 2.5e4 and --set material.kn=2.5e4 are 25000. The locale must exist (scripts/install-deps.sh
// generates it): a missing one fails the test rather than letting it pass without proving anything.
