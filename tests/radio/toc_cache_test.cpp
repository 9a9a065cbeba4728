#include "radio/toc_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "fake_vehicle.hpp"

using namespace ns::radio;

namespace {

Toc sampleToc(uint32_t crc = 0xDEADBEEF) {
    using namespace ns::crtp::param_type;
    return Toc(TocKind::Param, crc,
               {TocEntry{0, kFloat, "pid_rate", "roll_kp"},
                TocEntry{1, static_cast<uint8_t>(kUint8 | kReadOnly), "deck", "bcLoco"},
                TocEntry{2, kInt16, "ctrl", "offset"}});
}

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const std::filesystem::path& p, const std::string& s) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << s;
}

}  // namespace

TEST(Toc, LooksUpByFullNameGroupAndNameAndId) {
    const Toc toc = sampleToc();
    ASSERT_NE(toc.find("ctrl.offset"), nullptr);
    EXPECT_EQ(toc.find("ctrl.offset")->id, 2);
    EXPECT_EQ(toc.find("deck", "bcLoco")->id, 1);
    EXPECT_EQ(toc.byId(0)->fullName(), "pid_rate.roll_kp");
    EXPECT_EQ(toc.find("ctrl.nothing"), nullptr);
    EXPECT_EQ(toc.byId(3), nullptr);
}

TEST(TocCache, SerializeParseRoundTrip) {
    const Toc toc = sampleToc();
    const auto back = TocCache::parse(TocCache::serialize(toc));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->kind(), TocKind::Param);
    EXPECT_EQ(back->crc(), 0xDEADBEEFu);
    ASSERT_EQ(back->size(), toc.size());
    for (std::size_t i = 0; i < toc.size(); ++i) {
        EXPECT_EQ(back->entries()[i].fullName(), toc.entries()[i].fullName());
        EXPECT_EQ(back->entries()[i].type, toc.entries()[i].type);
    }
}

TEST(TocCache, EveryCorruptionIsRejected) {
    const std::string good = TocCache::serialize(sampleToc());
    ASSERT_TRUE(TocCache::parse(good));
    // Any single changed byte, and any truncation, must be caught.
    for (std::size_t i = 0; i < good.size(); ++i) {
        std::string bad = good;
        bad[i] = static_cast<char>(bad[i] ^ 0x01);
        EXPECT_FALSE(TocCache::parse(bad)) << "flipped byte " << i;
    }
    for (std::size_t n = 0; n < good.size(); ++n) {
        EXPECT_FALSE(TocCache::parse(good.substr(0, n))) << "truncated to " << n;
    }
    EXPECT_FALSE(TocCache::parse(good + "extra\n"));
}

TEST(TocCache, RejectsAnInvalidTypeEvenWithAGoodChecksum) {
    // A file whose checksum is right but whose content is not a TOC (a group marker as type).
    Toc bad(TocKind::Param, 1, {TocEntry{0, 0x81, "g", "n"}});
    EXPECT_FALSE(TocCache::parse(TocCache::serialize(bad)));
    Toc bad_log(TocKind::Log, 1, {TocEntry{0, 9, "g", "n"}});
    EXPECT_FALSE(TocCache::parse(TocCache::serialize(bad_log)));
}

TEST(TocCache, StoreLoadByKindCrcAndCount) {
    fake::TempDir dir;
    TocCache cache(dir.path() / "sub" / "toc");
    const Toc toc = sampleToc(0x1234);
    ASSERT_TRUE(cache.store(toc));
    EXPECT_TRUE(std::filesystem::exists(cache.pathFor(TocKind::Param, 0x1234)));
    EXPECT_TRUE(cache.load(TocKind::Param, 0x1234).has_value());
    EXPECT_TRUE(cache.load(TocKind::Param, 0x1234, 3).has_value());
    EXPECT_FALSE(cache.load(TocKind::Param, 0x1234, 4).has_value());  // count disagrees
    EXPECT_FALSE(cache.load(TocKind::Param, 0x1235).has_value());     // other CRC
    EXPECT_FALSE(cache.load(TocKind::Log, 0x1234).has_value());       // other kind
    // No temporary files left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(cache.directory())) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
}

TEST(TocCache, AFileRenamedToAnotherCrcIsRejected) {
    fake::TempDir dir;
    TocCache cache(dir.path());
    ASSERT_TRUE(cache.store(sampleToc(0x1111)));
    std::filesystem::copy_file(cache.pathFor(TocKind::Param, 0x1111),
                               cache.pathFor(TocKind::Param, 0x2222));
    EXPECT_FALSE(cache.load(TocKind::Param, 0x2222).has_value());
}

TEST(TocCache, DisabledCacheNeitherStoresNorLoads) {
    TocCache cache;
    EXPECT_FALSE(cache.enabled());
    EXPECT_FALSE(cache.store(sampleToc()));
    EXPECT_FALSE(cache.load(TocKind::Param, 0xDEADBEEF).has_value());
}

TEST(TocCache, DefaultDirectoryFollowsXdgCacheHome) {
    const char* old = std::getenv("XDG_CACHE_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(TocCache::defaultDirectory(), std::filesystem::path("/tmp/xdg-test/nanoswarm/toc"));
    if (old) {
        ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
    } else {
        ::unsetenv("XDG_CACHE_HOME");
    }
}

TEST(TocCache, CorruptFileOnDiskIsIgnored) {
    fake::TempDir dir;
    TocCache cache(dir.path());
    ASSERT_TRUE(cache.store(sampleToc(0x77)));
    const auto path = cache.pathFor(TocKind::Param, 0x77);
    std::string text = readFile(path);
    text[text.size() / 2] = 'X';
    writeFile(path, text);
    EXPECT_FALSE(cache.load(TocKind::Param, 0x77).has_value());
}
