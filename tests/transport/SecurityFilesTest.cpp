// The checks of the DDS-Security files (SecurityFiles.hpp), on folders made by
// scripts/make-security in a temporary directory. No DDS participant is created.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mapcomm/transport/SecurityFiles.hpp"

using namespace mapcomm::transport;
namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(MAPCOMM_SOURCE_DIR) + "/scripts/make-security";

class SecurityFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("mapcomm-security-test-" + std::to_string(::getpid()));
    fs::create_directories(root_);
    make("good");
    make("other");  // another CA
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static void make(const std::string& name, const std::string& extra = "") {
    const std::string command = kScript + " " + (root_ / name).string() + " " + extra + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  // A copy of the good folder, to break one file in.
  static fs::path copyOfGood(const std::string& name) {
    const fs::path to = root_ / name;
    fs::remove_all(to);
    fs::copy(root_ / "good", to);
    return to;
  }
  static void expectRejected(const fs::path& dir, const std::string& role, const std::string& file,
                             const std::string& why, std::time_t now = std::time(nullptr)) {
    try {
      resolveSecurityFiles(dir.string(), role, now);
      ADD_FAILURE() << "accepted " << dir << "; expected an error naming " << file;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find((dir / file).string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  static inline fs::path root_;
};

TEST_F(SecurityFilesTest, AFolderOfMakeSecurityIsAccepted) {
  for (const std::string role : {"actor", "sensor"}) {
    const SecurityFiles files = resolveSecurityFiles((root_ / "good").string(), role);
    EXPECT_EQ(files.identityCa, (root_ / "good" / "ca.pem").string());
    EXPECT_EQ(files.certificate, (root_ / "good" / (role + ".pem")).string());
    EXPECT_EQ(files.privateKey, (root_ / "good" / (role + ".key")).string());
    EXPECT_EQ(files.governance, (root_ / "good" / "governance.p7s").string());
    EXPECT_EQ(files.permissions, (root_ / "good" / ("permissions-" + role + ".p7s")).string());
    EXPECT_EQ(files.subject, "CN=mapcomm " + role + ",O=mapcomm,C=XX");
  }
}

TEST_F(SecurityFilesTest, MissingFilesAreNamed) {
  for (const std::string file : {"ca.pem", "actor.pem", "actor.key", "governance.p7s", "permissions-actor.p7s"}) {
    const fs::path dir = copyOfGood("missing");
    fs::remove(dir / file);
    expectRejected(dir, "actor", file, "missing");
  }
  EXPECT_THROW(resolveSecurityFiles((root_ / "nowhere").string(), "actor"), std::invalid_argument);
}

TEST_F(SecurityFilesTest, ExpiredAndNotYetValidCertificatesAreRejected) {
  const std::time_t now = std::time(nullptr);
  // The CA is checked first; it and the identities are valid for 10 years.
  expectRejected(root_ / "good", "actor", "ca.pem", "has expired", now + 11L * 366 * 24 * 3600);
  expectRejected(root_ / "good", "actor", "ca.pem", "not valid yet", now - 24 * 3600);
  // An identity made with a window in the past, by the folder's own (valid) CA.
  const fs::path dir = copyOfGood("expired");
  fs::remove(dir / "actor.pem");
  fs::remove(dir / "actor.key");
  make("expired", "--not-before 20200101000000Z --not-after 20210101000000Z");
  expectRejected(dir, "actor", "actor.pem", "has expired: notAfter Jan  1 00:00:00 2021 GMT");
  EXPECT_NO_THROW(resolveSecurityFiles(dir.string(), "sensor"));
}

TEST_F(SecurityFilesTest, PermissionsOfAnotherSubjectAreRejected) {
  const fs::path dir = copyOfGood("swapped");
  fs::copy_file(dir / "permissions-sensor.p7s", dir / "permissions-actor.p7s", fs::copy_options::overwrite_existing);
  expectRejected(dir, "actor", "permissions-actor.p7s", "no grant names the subject");
}

TEST_F(SecurityFilesTest, FilesOfAnotherCaAreRejected) {
  const fs::path dir = copyOfGood("mixed");
  fs::copy_file(root_ / "other" / "actor.pem", dir / "actor.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(root_ / "other" / "actor.key", dir / "actor.key", fs::copy_options::overwrite_existing);
  expectRejected(dir, "actor", "actor.pem", "not issued by");
  fs::copy_file(root_ / "good" / "actor.pem", dir / "actor.pem", fs::copy_options::overwrite_existing);
  expectRejected(dir, "actor", "actor.key", "not the key of");
  fs::copy_file(root_ / "good" / "actor.key", dir / "actor.key", fs::copy_options::overwrite_existing);
  fs::copy_file(root_ / "other" / "governance.p7s", dir / "governance.p7s", fs::copy_options::overwrite_existing);
  expectRejected(dir, "actor", "governance.p7s", "not signed by the CA");
}

TEST_F(SecurityFilesTest, AnEncryptedKeyIsRejectedWithoutPrompting) {
  const fs::path dir = copyOfGood("encrypted");
  const std::string command = "openssl pkey -in " + (dir / "actor.key").string() + " -aes256 -passout pass:secret -out " +
                              (dir / "actor.key.enc").string() + " && mv " + (dir / "actor.key.enc").string() + " " +
                              (dir / "actor.key").string() + " < /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  expectRejected(dir, "actor", "actor.key", "not an unencrypted PEM key");
}

TEST_F(SecurityFilesTest, AnEditedSignedDocumentIsRejected) {
  const fs::path dir = copyOfGood("edited");
  std::ifstream in(dir / "permissions-actor.p7s");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("mapcomm_plan");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "mapcomm_*   ");
  std::ofstream(dir / "permissions-actor.p7s") << text;
  expectRejected(dir, "actor", "permissions-actor.p7s", "not signed by the CA");
}

TEST(SameSubject, ComparesAttributesInOrder) {
  EXPECT_TRUE(sameSubject("CN=mapcomm actor,O=mapcomm,C=XX", "CN=mapcomm actor, O=mapcomm, C=XX"));
  EXPECT_TRUE(sameSubject("cn=mapcomm actor,o=mapcomm,c=XX", "CN=mapcomm actor,O=mapcomm,C=XX"));
  EXPECT_FALSE(sameSubject("CN=mapcomm actor,O=mapcomm,C=XX", "C=XX,O=mapcomm,CN=mapcomm actor"));
  EXPECT_FALSE(sameSubject("CN=mapcomm Actor,O=mapcomm,C=XX", "CN=mapcomm actor,O=mapcomm,C=XX"));
  EXPECT_FALSE(sameSubject("CN=a\\,b", "CN=a,b"));
}

}  // namespace
