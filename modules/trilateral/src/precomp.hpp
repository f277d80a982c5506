// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_PRECOMP_HPP
#define OPENCV_TRILATERAL_PRECOMP_HPP

#include "opencv2/core.hpp"
#include "opencv2/core/utility.hpp"
#include "opencv2/trilateral.hpp"
#include "opencv2/trilateral/stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cv {
namespace trilateral {

/** Checks the "name" entry that the classes' write() stores. Names are valid FileStorage keys
(Algorithm::save() writes the object under getDefaultName()); the dotted names that earlier
versions wrote ("trilateral.TrilateralFilter") are read too. */
inline void checkStoredName(const FileNode& fn, const String& defaultName, const String& className)
{
    const FileNode name = fn["name"];
    if (!name.isString() || ((String)name != defaultName && (String)name != "trilateral." + className))
        CV_Error_(Error::StsBadArg, ("the file node is not a %s: its 'name' entry must be '%s'",
                                     className.c_str(), defaultName.c_str()));
}

}} // namespace cv::trilateral

#endif
