// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Algorithm::save() and Algorithm::load<T>() of the three classes, in YAML and JSON.

#include "test_precomp.hpp"

#include <cstdio>

namespace opencv_test { namespace {

// Saves `a` to a temporary file of the given extension, checks that the file names the object
// by its default name at the top level, and loads it back with Algorithm::load<T>.
template<typename T>
Ptr<T> saveAndLoad(const Ptr<T>& a, const std::string& ext)
{
    const std::string path = cv::tempfile(ext.c_str());
    a->save(path);
    Ptr<T> b;
    {
        FileStorage fs(path, FileStorage::READ);
        EXPECT_TRUE(fs.isOpened()) << path;
        EXPECT_FALSE(fs[a->getDefaultName()].empty()) << path;
        EXPECT_EQ((std::string)fs[a->getDefaultName()]["name"], a->getDefaultName());
        b = Algorithm::load<T>(path);
        // Also by the object's name, as a file holding several objects is read.
        EXPECT_FALSE(Algorithm::load<T>(path, a->getDefaultName()).empty());
    }
    std::remove(path.c_str());
    return b;
}

class Trilateral_SaveLoadFormat : public testing::TestWithParam<std::string> {};

TEST_P(Trilateral_SaveLoadFormat, filter)
{
    Ptr<TrilateralFilter> f = createTrilateralFilter(5.5, 0.18, TRILATERAL_TUNING_PAPER);
    f->setSigmaGradient(0.25);
    f->setRegionThreshold(0.125);
    f->setSigmaRange(2.0);
    f->setMaxRegionLevel(3);
    Ptr<TrilateralFilter> g = saveAndLoad(f, GetParam());
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g->getSigmaSpace(), 5.5);
    EXPECT_EQ(g->getBeta(), 0.18);
    EXPECT_EQ(g->getTuning(), (int)TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(g->getSigmaGradient(), 0.25);
    EXPECT_EQ(g->getRegionThreshold(), 0.125);
    EXPECT_EQ(g->getSigmaRange(), 2.0);
    EXPECT_EQ(g->getMaxRegionLevel(), 3);
}

TEST_P(Trilateral_SaveLoadFormat, tonemap)
{
    Ptr<TonemapTrilateral> t = createTonemapTrilateral(1.8f, 3.5f, 0.9f, 12.f, 0.2f);
    t->setSigmaRange(0.3f);
    t->setBaseFilter(TONEMAP_BASE_BILATERAL);
    Ptr<TonemapTrilateral> u = saveAndLoad(t, GetParam());
    ASSERT_FALSE(u.empty());
    EXPECT_EQ(u->getGamma(), 1.8f);
    EXPECT_EQ(u->getContrast(), 3.5f);
    EXPECT_EQ(u->getSaturation(), 0.9f);
    EXPECT_EQ(u->getSigmaSpace(), 12.f);
    EXPECT_EQ(u->getBeta(), 0.2f);
    EXPECT_EQ(u->getSigmaRange(), 0.3f);
    EXPECT_EQ(u->getBaseFilter(), (int)TONEMAP_BASE_BILATERAL);
}

TEST_P(Trilateral_SaveLoadFormat, mesh_filter)
{
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0.5, TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3);
    f->setBeta(0.2);
    f->setTuning(TRILATERAL_TUNING_PAPER);
    f->setSigmaNormal(0.35);
    f->setRegionThreshold(0.25);
    f->setSigmaNormalRange(0.3);
    f->setSigmaDistance(0.05);
    f->setFitNormalWeight(0.5);
    f->setFitTangentWeight(2.0);
    Ptr<TrilateralMeshFilter> g = saveAndLoad(f, GetParam());
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g->getSigmaSpace(), 0.5);
    EXPECT_EQ(g->getSolver(), (int)TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(g->getIterations(), 3);
    EXPECT_EQ(g->getBeta(), 0.2);
    EXPECT_EQ(g->getTuning(), (int)TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(g->getSigmaNormal(), 0.35);
    EXPECT_EQ(g->getRegionThreshold(), 0.25);
    EXPECT_EQ(g->getSigmaNormalRange(), 0.3);
    EXPECT_EQ(g->getSigmaDistance(), 0.05);
    EXPECT_EQ(g->getFitNormalWeight(), 0.5);
    EXPECT_EQ(g->getFitTangentWeight(), 2.0);
}

TRILATERAL_INSTANTIATE_TEST_SUITE_P(/**/, Trilateral_SaveLoadFormat, testing::Values(".yml", ".json", ".xml"));

TEST(Trilateral_SaveLoad, names_are_file_storage_keys)
{
    // FileStorage keys may hold letters, digits, '_' and '-' only.
    const std::vector<std::string> names = { createTrilateralFilter()->getDefaultName(),
                                             createTonemapTrilateral()->getDefaultName(),
                                             createTrilateralMeshFilter()->getDefaultName() };
    for (const std::string& n : names)
    {
        ASSERT_FALSE(n.empty());
        for (char c : n)
            EXPECT_TRUE(std::isalnum((unsigned char)c) || c == '_' || c == '-') << n;
    }
    EXPECT_EQ(names[0], "opencv_trilateral_TrilateralFilter");
    EXPECT_EQ(names[1], "opencv_trilateral_TonemapTrilateral");
    EXPECT_EQ(names[2], "opencv_trilateral_TrilateralMeshFilter");
}

TEST(Trilateral_SaveLoad, load_from_string_and_earlier_names)
{
    Ptr<TrilateralFilter> f = createTrilateralFilter(6.0);
    FileStorage out(".yml", FileStorage::WRITE | FileStorage::MEMORY);
    out << f->getDefaultName() << "{";
    f->write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();
    Ptr<TrilateralFilter> g = Algorithm::loadFromString<TrilateralFilter>(text);
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g->getSigmaSpace(), 6.0);

    // Nodes that earlier versions wrote carry the dotted name; they still read.
    std::string earlier = text;
    const size_t at = earlier.find("name: opencv_trilateral_TrilateralFilter");
    ASSERT_NE(at, std::string::npos) << text;
    earlier.replace(at, std::string("name: opencv_trilateral_TrilateralFilter").size(), "name: \"trilateral.TrilateralFilter\"");
    g = Algorithm::loadFromString<TrilateralFilter>(earlier);
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g->getSigmaSpace(), 6.0);

    // Another class's node is refused with a message that names the class expected.
    FileStorage other(".yml", FileStorage::WRITE | FileStorage::MEMORY);
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    other << t->getDefaultName() << "{";
    t->write(other);
    other << "}";
    const std::string tonemapText = other.releaseAndGetString();
    try
    {
        Algorithm::loadFromString<TrilateralFilter>(tonemapText);
        ADD_FAILURE() << "a TonemapTrilateral node was read as a TrilateralFilter";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.err.find("opencv_trilateral_TrilateralFilter"), std::string::npos) << e.err;
    }
}

}} // namespace
