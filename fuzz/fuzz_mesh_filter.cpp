// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// libFuzzer target: cv::trilateral::trilateralMeshFilter / TrilateralMeshFilter on fuzzed vertex,
// normal and face arrays (layouts, types, coordinates with NaN/Inf, indices out of range,
// degenerate and duplicate faces) and fuzzed parameters. Bad input must give a cv::Exception; a
// valid call must give positions of the input's layout and type, finite where the input is.

#include "fuzz_common.hpp"

#include <opencv2/trilateral.hpp>

namespace tri = cv::trilateral;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    FuzzedDataProvider in(data, size);
    // Input limits: at most 96 vertices and 192 faces.
    const int n = in.ConsumeIntegralInRange<int>(0, 96), m = in.ConsumeIntegralInRange<int>(0, 192);
    const int depth = in.ConsumeBool() ? CV_64F : in.ConsumeBool() ? CV_32F : CV_32S;
    const bool packed = in.ConsumeBool();   // N x 1 three-channel instead of N x 3
    const double sigma = in.ConsumeBool() ? 0.0 : fuzz::pickDouble(in, 0.0, 3.0);
    static const int solvers[] = {tri::TRILATERAL_MESH_SOLVER_AUTO, tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM,
                                  tri::TRILATERAL_MESH_SOLVER_CERES, 7};
    const int solver = solvers[in.ConsumeIntegralInRange<int>(0, 3)];
    // Up to 3 passes mostly; the ceiling (100) and beyond it (1e9, INT_MAX: refused) sometimes.
    const int iterations = in.ConsumeBool() ? -1 : in.ConsumeIntegralInRange<int>(0, 15) == 0 ? 100
                                                 : fuzz::pickInt(in, -1, 3);
    const bool useAlgorithm = in.ConsumeBool(), withNormals = in.ConsumeBool();
    double overrides[7];
    for (double& o : overrides)
        o = in.ConsumeBool() ? 0.0 : fuzz::pickDouble(in, 0.0, 1.0);
    const bool grid = in.ConsumeBool();   // coordinates from a noisy grid instead of raw bytes

    cv::Mat V = packed ? cv::Mat(n, 1, CV_MAKETYPE(depth, 3)) : cv::Mat(n, 3, depth);
    cv::Mat F(m, 3, CV_32S), N;
    if (grid && depth != CV_32S && n > 0)
    {
        // A height field on an 8-wide grid: faces between neighbours make a real surface.
        for (int i = 0; i < n; i++)
        {
            const double p[3] = {(double)(i % 8), (double)(i / 8), in.ConsumeFloatingPointInRange<double>(-0.3, 0.3)};
            for (int k = 0; k < 3; k++)
            {
                if (depth == CV_64F) V.ptr<double>()[i * 3 + k] = p[k];
                else V.ptr<float>()[i * 3 + k] = (float)p[k];
            }
        }
        for (int f = 0; f < m; f++)
        {
            const int i = in.ConsumeIntegralInRange<int>(0, std::max(0, n - 10));
            const bool upper = in.ConsumeBool();
            int* t = F.ptr<int>(f);
            t[0] = i; t[1] = upper ? i + 9 : i + 1; t[2] = upper ? i + 8 : i + 9;
            if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
                t[in.ConsumeIntegralInRange<int>(0, 2)] = fuzz::pickInt(in, -1, n);   // a bad index
        }
    }
    else
    {
        fuzz::fillBytes(in, V);
        for (int f = 0; f < m; f++)
            for (int k = 0; k < 3; k++)
                F.ptr<int>(f)[k] = in.ConsumeIntegralInRange<int>(-1, n);
    }
    if (withNormals)
    {
        N.create(V.rows, V.cols, V.type());
        fuzz::fillBytes(in, N);
    }
    const bool finiteInput = depth == CV_32S || n == 0 || fuzz::finiteAndBounded(V, 1e6);
    if (fuzz::verbose())
        std::fprintf(stderr, "n %d m %d depth %d packed %d sigma %g solver %d iterations %d algorithm %d normals %d "
                     "overrides %g %g %g %g %g %g %g grid %d\n", n, m, depth, (int)packed, sigma, solver, iterations,
                     (int)useAlgorithm, (int)withNormals, overrides[0], overrides[1], overrides[2], overrides[3],
                     overrides[4], overrides[5], overrides[6], (int)grid);

    try
    {
        cv::Mat dst, dstNormals;
        if (useAlgorithm)
        {
            cv::Ptr<tri::TrilateralMeshFilter> f = tri::createTrilateralMeshFilter(sigma, solver, iterations);
            f->setSigmaNormal(overrides[0]);
            f->setRegionThreshold(overrides[1]);
            f->setSigmaNormalRange(overrides[2]);
            f->setSigmaDistance(overrides[3]);
            f->setFitNormalWeight(overrides[4]);
            f->setFitTangentWeight(overrides[5]);
            f->setFitMembraneWeight(overrides[6]);
            f->filter(V, F, dst, N, dstNormals);
            cv::Mat regions, faceNormals;
            f->getRegionSize(regions);
            f->getFilteredFaceNormals(faceNormals);
        }
        else
            tri::trilateralMeshFilter(V, F, dst, sigma, solver, N, dstNormals);
        if (n > 0)
        {
            FUZZ_EXPECT(dst.type() == V.type() && dst.size() == V.size());
            if (finiteInput)
                FUZZ_EXPECT(fuzz::finiteAndBounded(dst, 1e12));
        }
    }
    catch (const cv::Exception&)
    {
    }
    return 0;
}
