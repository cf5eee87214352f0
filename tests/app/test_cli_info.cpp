#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_command.h"

using pronk::test::run_pronk;

TEST(CliInfo, JsonHasTheDocumentedKeys) {
  const auto r = run_pronk("info --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("mass_kg").get<double>(), 26.8, 0.05);
  ASSERT_EQ(j.at("com_m").size(), 3u);
  ASSERT_EQ(j.at("joints").size(), 12u);
  EXPECT_EQ(j["joints"][0].at("name"), "LF_HAA");
  EXPECT_EQ(j["joints"][11].at("name"), "RH_KFE");
  EXPECT_DOUBLE_EQ(j["joints"][2].at("upper_rad").get<double>(), -0.1);
  EXPECT_DOUBLE_EQ(j["joints"][5].at("effort_nm").get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(j["joints"][5].at("velocity_radps").get<double>(), 10.0);
  ASSERT_EQ(j.at("legs").size(), 4u);
  EXPECT_EQ(j["legs"][2].at("name"), "LH");
  EXPECT_DOUBLE_EQ(j["legs"][2].at("hip_m")[0].get<double>(), -0.2525);
  EXPECT_DOUBLE_EQ(j["legs"][2].at("segment_lengths_m")[1].get<double>(), 0.2);
}

TEST(CliInfo, HumanReadableListsJoints) {
  const auto r = run_pronk("info");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("26.820 kg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RH_KFE"), std::string::npos);
}

TEST(Cli, VersionAndHelp) {
  auto r = run_pronk("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("pronk "), std::string::npos);
  r = run_pronk("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("info"), std::string::npos);
}

TEST(Cli, UnknownSubcommandOrOptionIsAUsageError) {
  auto r = run_pronk("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(r.err.empty());
  EXPECT_TRUE(r.out.empty());
  r = run_pronk("info --no-such-option");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no-such-option"), std::string::npos) << r.err;
}

TEST(CliInfo, BadModelFileIsOneClearError) {
  const std::string bad = "/tmp/pronk_cli_bad_" + std::to_string(::getpid()) + ".urdf";
  { std::ofstream(bad) << "<robot name='x'>"; }
  const auto r = run_pronk("info --urdf " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  std::filesystem::remove(bad);
}

TEST(CliPlot, DrawsAnOptimizeHistoryAndRejectsOtherFiles) {
  const std::string dir = "/tmp/pronk_cli_plot_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  {
    std::ofstream h(dir + "/h.csv");
    h << "evaluation,generation,stage,cost,fell,flight_fraction,mean_speed_mps\n";
    for (int i = 1; i <= 40; ++i) h << i << "," << (i + 9) / 10 << ",0," << (i % 7 == 0 ? 1500.0 : 10.0 / i) << ","
                                    << (i % 7 == 0) << ",0.1,0.2\n";
  }
  auto r = run_pronk("plot --history " + dir + "/h.csv --out " + dir + "/f.png --size 640x400");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(dir + "/f.png"), 1000u);
  EXPECT_NE(r.out.find("40 roll-outs"), std::string::npos) << r.out;
  { std::ofstream(dir + "/bad.csv") << "a,b,c\n1,2,3\n"; }
  r = run_pronk("plot --history " + dir + "/bad.csv --out " + dir + "/g.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not a pronk optimize history"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/g.png"));
  r = run_pronk("plot --history " + dir + "/h.csv --out " + dir + "/g.png --size 10x10");
  EXPECT_EQ(r.status, 1);
  std::filesystem::remove_all(dir);
}
