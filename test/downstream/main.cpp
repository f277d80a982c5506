// A downstream program of the installed (or embedded) trilateral module: filters a noisy ramp
// with a step and checks that the noise went down and the step stayed.

#include <opencv2/core.hpp>
#include <opencv2/trilateral.hpp>

#include <cmath>
#include <cstdio>

int main()
{
    cv::Mat clean(32, 64, CV_32F);
    for (int y = 0; y < clean.rows; y++)
        for (int x = 0; x < clean.cols; x++)
            clean.at<float>(y, x) = 0.01f * x + (x >= 32 ? 1.f : 0.f);
    cv::Mat noise(clean.size(), CV_32F);
    cv::RNG(5).fill(noise, cv::RNG::NORMAL, 0, 0.02);
    const cv::Mat noisy = clean + noise;
    cv::Mat dst;
    cv::trilateral::trilateralFilter(noisy, dst, 3.0);
    const double before = cv::norm(noisy, clean, cv::NORM_L2) / std::sqrt((double)clean.total());
    const double after = cv::norm(dst, clean, cv::NORM_L2) / std::sqrt((double)clean.total());
    const double step = cv::mean(dst.col(34))[0] - cv::mean(dst.col(29))[0];
    std::printf("downstream: RMSE %.4f -> %.4f, step %.3f (%s)\n", before, after, step,
                cv::trilateral::createTrilateralFilter()->getDefaultName().c_str());
    return after < 0.6 * before && step > 0.9 ? 0 : 1;
}
