// Plugin loading: what is found, what is refused and why, and how long a library stays loaded.
#include "tuner/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tuner/error.hpp"
#include "tuner/evaluator.hpp"

namespace tuner {
namespace {

namespace fs = std::filesystem;
const fs::path kFolder = TEST_PLUGIN_FOLDER;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool any_warning_has(const PluginRegistry& r, const std::string& text) {
  for (const auto& w : r.warnings())
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(Registry, FindsTheBundledPluginsBesideTheCoreLibraryWithoutAnyEnvironment) {
  const PluginRegistry registry(PluginRegistry::default_folders({}));
  for (const char* name : {"state-feedback", "lqr"})
    EXPECT_NO_THROW(registry.controller(name)) << name;
  EXPECT_NO_THROW(registry.plant("twsb"));
  for (const char* name : {"mpso", "mcs", "pso", "cs", "cmaes", "de", "random"})
    EXPECT_NO_THROW(registry.optimizer(name)) << name;
}

TEST(Registry, AMissingFileAndAFileThatIsNoPluginAreRefusedWithTheirReason) {
  EXPECT_NE(message_of([] { LoadedPlugin::load(kFolder / "nothing-here.so"); })
                .find("no such plugin file"),
            std::string::npos);
  const fs::path junk = fs::temp_directory_path() / "tuner-registry-test-junk.so";
  std::ofstream(junk) << "not an ELF file\n";
  EXPECT_NE(message_of([&] { LoadedPlugin::load(junk); }).find("not a shared object"),
            std::string::npos);
  fs::remove(junk);
  EXPECT_NE(message_of([] { LoadedPlugin::load(kFolder / "folder_bad/tuner-no-entry.so"); })
                .find("no 'tuner_plugin' entry point"),
            std::string::npos);
}

TEST(Registry, AnotherApiVersionIsRefusedNamingBothVersions) {
  const std::string m =
      message_of([] { LoadedPlugin::load(kFolder / "folder_bad/tuner-wrong-api.so"); });
  EXPECT_NE(m.find("API version 999"), std::string::npos) << m;
  EXPECT_NE(m.find("this engine has API version " + std::to_string(kApiVersion)),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("tuner-wrong-api.so"), std::string::npos) << m;
}

TEST(Registry, BadPluginsInAFolderAreWarningsAndTheGoodOnesStayUsable) {
  const PluginRegistry registry({kFolder / "folder_bad", kFolder / "folder_a"});
  EXPECT_TRUE(any_warning_has(registry, "tuner-wrong-api.so"));
  EXPECT_TRUE(any_warning_has(registry, "plugin kind 42"));
  EXPECT_TRUE(any_warning_has(registry, "tuner-no-entry.so"));
  EXPECT_NO_THROW(registry.controller("echo"));
  // Asked for by name, a refused plugin gives its reason, not "unknown".
  EXPECT_NE(message_of([&] { registry.controller("wrong-api"); }).find("999"), std::string::npos);
  // A factory that throws, and a factory of the wrong kind: clear messages naming the file.
  const std::string throwing = message_of([&] { registry.controller("throwing"); });
  EXPECT_NE(throwing.find("no licence for this controller"), std::string::npos) << throwing;
  EXPECT_NE(throwing.find("tuner-throwing.so"), std::string::npos) << throwing;
  EXPECT_NE(message_of([&] { registry.optimizer("mislabelled"); }).find("another kind"),
            std::string::npos);
}

TEST(Registry, AnUnknownNameListsWhatExists) {
  const PluginRegistry registry({kFolder / "folder_a"});
  const std::string m = message_of([&] { registry.controller("pid"); });
  EXPECT_NE(m.find("unknown controller 'pid'"), std::string::npos) << m;
  EXPECT_NE(m.find("echo"), std::string::npos) << m;
  EXPECT_THROW(registry.controller("pid"), UsageError);
}

TEST(Registry, TheFirstFolderWinsAndADuplicateIsAWarning) {
  const PluginRegistry registry({kFolder / "folder_b", kFolder / "folder_a"});
  ASSERT_EQ(registry.names(PluginKind::controller).size(), 1u);
  EXPECT_EQ(registry.plugins().front().info().version, "2.0.0");  // folder_b's copy
  EXPECT_TRUE(any_warning_has(registry, "is also in"));
}

TEST(Registry, AFactoryThatIsNotMadeIsARunErrorNamingTheFileAndTheOthersStayUsable) {
  const PluginRegistry registry({kFolder / "folder_bad", kFolder / "folder_a"});
  try {
    registry.controller("empty-factory");
    FAIL() << "a plugin that makes no factory was accepted";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tuner-empty-factory.so"), std::string::npos) << m;
    EXPECT_NE(m.find("failed to create its factory: no reason given"), std::string::npos) << m;
  }
  EXPECT_THROW(registry.controller("throwing"), RunError);
  EXPECT_NO_THROW(registry.controller("echo"));
}

TEST(Registry, AControllerFactoryThatReturnsNothingFailsTheEpisodeWithAMessage) {
  const PluginRegistry registry({kFolder / "folder_bad"});
  EvaluationProblem problem;
  problem.controller = registry.controller("no-controller");
  ScenarioCase scenario_case;  // the episode must end before the plant is needed
  const double gain = 0.0;
  const EpisodeResult r = evaluate_episode(problem, {&gain, 1}, scenario_case);
  EXPECT_EQ(r.status, EpisodeStatus::failed);
  EXPECT_EQ(r.message, "the controller factory returned no controller");
  EXPECT_EQ(r.steps, 0u);
}

TEST(Registry, ADuplicateIsAWarningNamingBothFilesAndTheFirstFoundIsUsed) {
  const PluginRegistry registry({kFolder / "folder_a", kFolder / "folder_b"});
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins().front().info().version, "1.0.0");  // folder_a's copy
  ASSERT_EQ(registry.warnings().size(), 1u);
  EXPECT_EQ(registry.warnings().front(),
            (kFolder / "folder_b/tuner-echo-copy.so").string() +
                ": controller 'echo' is also in " + (kFolder / "folder_a/tuner-echo.so").string() +
                ", which is used");
  EXPECT_NO_THROW(registry.controller("echo"));
}

TEST(Registry, ObjectsKeepTheirLibraryLoadedAfterTheRegistryIsGone) {
  std::shared_ptr<const ControllerFactory> factory;
  {
    const PluginRegistry registry({kFolder / "folder_a"});
    factory = registry.controller("echo");
  }
  // The registry and its LoadedPlugin are destroyed; the factory's code must still be there.
  const double gain = 0.25;
  std::unique_ptr<Controller> c = factory->create({&gain, 1}, {});
  factory.reset();
  EXPECT_DOUBLE_EQ(c->update(0.0, {}, {}), 0.25);  // the factory is gone, the controller lives
  EXPECT_EQ(factory.use_count(), 0);
}

}  // namespace
}  // namespace tuner
