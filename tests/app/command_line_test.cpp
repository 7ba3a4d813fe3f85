// ctest-labels: unit
// the command line as CLI11 parses it: each of CLI11's errors mapped to the command's own
// message and exit code 2, and what is parsed handed on unchanged (no simulation runs here)
#include "src/app/command_line.h"

#include <gtest/gtest.h>

#include <sstream>

#include "src/app/commands.h"

namespace shipmotion {
namespace {

struct Parsed {
  ParsedCommandLine result;
  std::string out, err;
};

Parsed parse(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  ParsedCommandLine result = parseCommandLine(args, out, err);
  return {result, out.str(), err.str()};
}

// a usage error: exit 2, nothing parsed, nothing on stdout, the message and the synopsis on
// stderr
void expectUsageError(const std::vector<std::string>& args, const std::string& message) {
  const Parsed p = parse(args);
  EXPECT_EQ(p.result.exit_code, kExitBadInput) << args.back();
  EXPECT_FALSE(p.result.line.has_value()) << args.back();
  EXPECT_EQ(p.out, "") << args.back();
  EXPECT_NE(p.err.find(message), std::string::npos) << "wanted '" << message << "' in\n" << p.err;
  EXPECT_NE(p.err.find("usage: shipmotion "), std::string::npos) << p.err;
}

TEST(CommandLine, ParsesOptionsFlagsAndTheScenarioInAnyOrder) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "s.yaml", "--out", "o", "--no-report"},
        std::vector<std::string>{"run", "--no-report", "--out=o", "s.yaml"},
        // given twice, the last --out counts
        std::vector<std::string>{"run", "--out", "first", "s.yaml", "--out", "o", "--no-report"}}) {
    const Parsed p = parse(args);
    ASSERT_TRUE(p.result.line.has_value()) << p.err;
    EXPECT_EQ(p.result.exit_code, kExitOk);
    EXPECT_EQ(p.result.line->command, "run");
    EXPECT_EQ(p.result.line->positionals, std::vector<std::string>{"s.yaml"});
    EXPECT_EQ(p.result.line->options, (std::map<std::string, std::string>{{"--out", "o"}}));
    EXPECT_EQ(p.result.line->flags, std::set<std::string>{"--no-report"});
  }
  const Parsed sweep = parse({"sweep", "S.yaml", "--jobs", "3", "--shard=1/4"});
  ASSERT_TRUE(sweep.result.line.has_value()) << sweep.err;
  EXPECT_EQ(sweep.result.line->options,
            (std::map<std::string, std::string>{{"--jobs", "3"}, {"--shard", "1/4"}}));
  EXPECT_TRUE(sweep.result.line->flags.empty());
  // a file named like a command is a file: one command per call
  const Parsed file = parse({"validate", "run"});
  ASSERT_TRUE(file.result.line.has_value()) << file.err;
  EXPECT_EQ(file.result.line->command, "validate");
  EXPECT_EQ(file.result.line->positionals, std::vector<std::string>{"run"});
  const Parsed demo = parse({"demo"});
  ASSERT_TRUE(demo.result.line.has_value()) << demo.err;
  EXPECT_TRUE(demo.result.line->positionals.empty());
}

TEST(CommandLine, EachParseErrorHasTheCommandsMessage) {
  expectUsageError({"run", "s.yaml", "--ot", "x"}, "unknown option '--ot'; did you mean '--out'?");
  expectUsageError({"sweep", "S.yaml", "--job", "2"}, "did you mean '--jobs'?");
  expectUsageError({"run", "s.yaml", "--out"}, "shipmotion run: --out needs a value");
  expectUsageError({"sweep", "S.yaml", "--jobs"}, "shipmotion sweep: --jobs needs a value");
  // `--out=` and `--out ''` would write into the current folder; `--out= x` must not take x
  expectUsageError({"run", "s.yaml", "--out="}, "--out is empty: give a value (a folder;");
  expectUsageError({"run", "--out=", "s.yaml"}, "--out is empty");
  expectUsageError({"compare", "s.yaml", "--out", ""}, "--out is empty");
  expectUsageError({"sweep", "S.yaml", "--shard="}, "--shard is empty: give a value\n");
  expectUsageError({"run", "s.yaml", "--no-report=yes"}, "--no-report takes no value");
  expectUsageError({"run"}, "shipmotion run: expected 1 argument, got 0");
  expectUsageError({"run", "a.yaml", "b.yaml", "c.yaml"}, "expected 1 argument, got 3");
  expectUsageError({"demo", "x.yaml"}, "shipmotion demo: expected 0 arguments, got 1");
  expectUsageError({"validate", "s.yaml", "--version"}, "unknown option '--version'");
}

TEST(CommandLine, AnUnknownOrMissingCommandShowsTheMainUsage) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"rn", "s.yaml"}, std::vector<std::string>{"--out", "o", "run"},
        std::vector<std::string>{}}) {
    const Parsed p = parse(args);
    EXPECT_EQ(p.result.exit_code, kExitBadInput);
    EXPECT_FALSE(p.result.line.has_value());
    EXPECT_EQ(p.out, "");
    EXPECT_NE(p.err.find(getMainUsage()), std::string::npos) << p.err;
  }
  EXPECT_NE(parse({"rn"}).err.find("shipmotion: unknown command 'rn'; did you mean 'run'?\n"),
            std::string::npos);
  EXPECT_NE(parse({"--out", "o", "run"}).err.find("unknown command '--out'"), std::string::npos);
}

TEST(CommandLine, HelpAndVersionGoToStandardOutputAndExitZero) {
  for (const char* word : {"--help", "-h", "help"}) {
    const Parsed p = parse({word});
    EXPECT_EQ(p.result.exit_code, kExitOk) << word;
    EXPECT_EQ(p.out, getMainUsage()) << word;
    EXPECT_EQ(p.err, "");
  }
  for (const char* word : {"--version", "version"}) {
    const Parsed p = parse({word});
    EXPECT_EQ(p.result.exit_code, kExitOk) << word;
    EXPECT_EQ(p.out, std::string("shipmotion ") + SHIPMOTION_VERSION + "\n");
  }
  // a command's help: its synopsis and text first, then every option with what it does
  const Parsed sweep = parse({"sweep", "--help"});
  EXPECT_EQ(sweep.result.exit_code, kExitOk);
  EXPECT_EQ(sweep.out.rfind("usage: shipmotion sweep SWEEP.yaml [--jobs N]", 0), 0u) << sweep.out;
  for (const char* option : {"--merge", "--jobs", "--shard", "--out DIR", "SWEEP.yaml"})
    EXPECT_NE(sweep.out.find(std::string("\n  ") + option), std::string::npos) << option;
  EXPECT_NE(sweep.out.find("SLURM_ARRAY_TASK_ID"), std::string::npos);
  // help wins over a missing scenario
  const Parsed run = parse({"run", "-h"});
  EXPECT_EQ(run.result.exit_code, kExitOk);
  EXPECT_NE(run.out.find("--no-report"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace shipmotion
