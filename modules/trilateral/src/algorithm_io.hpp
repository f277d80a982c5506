// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Reading an Algorithm's parameters from a FileNode, the same way in every class of the module:
// the "name" entry must be the class's, each parameter goes through its setter (so that a bad
// file is reported like a bad argument), and a missing entry keeps the current value, as
// OpenCV's own Algorithms do.

#ifndef OPENCV_TRILATERAL_ALGORITHM_IO_HPP
#define OPENCV_TRILATERAL_ALGORITHM_IO_HPP

#include "opencv2/core.hpp"

namespace cv {
namespace trilateral {
namespace impl {

/** Checks the "name" entry that the classes' write() stores. Names are valid FileStorage keys
(Algorithm::save() writes the object under getDefaultName(), "opencv_trilateral_<Class>"); the
dotted names that earlier versions wrote ("trilateral.<Class>") are read too. */
inline void checkAlgorithmName(const FileNode& fn, const String& name)
{
    const String prefix = "opencv_trilateral_";
    CV_Assert(name.compare(0, prefix.size(), prefix) == 0);
    const String oldName = "trilateral." + name.substr(prefix.size());
    const FileNode n = fn["name"];
    if (!(n.isString() && ((String)n == name || (String)n == oldName)))
        CV_Error_(Error::StsBadArg, ("the file node is not a %s: its 'name' entry must be '%s'",
                                     name.substr(prefix.size()).c_str(), name.c_str()));
}

//! (obj->*set)(value of the entry @p key) when @p fn has that entry; nothing otherwise.
template<typename Obj, typename C, typename T>
void readParam(const FileNode& fn, const char* key, Obj* obj, void (C::*set)(T))
{
    const FileNode n = fn[key];
    if (!n.empty())
        (obj->*set)((T)n);
}

}}} // namespace cv::trilateral::impl

#endif
