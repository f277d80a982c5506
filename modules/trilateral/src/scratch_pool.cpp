// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The scratch pool of scratch_pool.hpp: an OpenCV MatAllocator over a list of free blocks.

#include "precomp.hpp"
#include "scratch_pool.hpp"
#include "stages.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <unordered_map>

namespace cv {
namespace trilateral {
namespace impl {

namespace {

size_t limitFromEnvironment()
{
    const size_t fallback = (size_t)128 << 20;
    const char* s = std::getenv("OPENCV_TRILATERAL_BUFFERPOOL_LIMIT");
    if (!s || !*s)
        return fallback;   // unset, or set to nothing
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s, &end, 10);
    if (!(*s >= '0' && *s <= '9') || *end != '\0')
        CV_Error_(Error::StsBadArg, ("OPENCV_TRILATERAL_BUFFERPOOL_LIMIT must be a number of bytes, not '%s'", s));
    return (size_t)v;
}

//! "Compute the step" in MatAllocator::allocate (CV_AUTOSTEP of OpenCV's C API).
const size_t kAutoStep = 0x7fffffff;

class ScratchAllocator CV_FINAL : public MatAllocator
{
public:
    ScratchAllocator() : limit_(limitFromEnvironment()) {}

    UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step, AccessFlag,
                       UMatUsageFlags) const CV_OVERRIDE
    {
        size_t total = CV_ELEM_SIZE(type);
        for (int i = dims - 1; i >= 0; i--)
        {
            if (step)
            {
                if (data0 && step[i] != kAutoStep)
                {
                    CV_Assert(total <= step[i]);
                    total = step[i];
                }
                else
                    step[i] = total;
            }
            total *= sizes[i];
        }
        uchar* data = data0 ? (uchar*)data0 : take(total);   // may throw: before the UMatData
        UMatData* u = new UMatData(this);
        u->size = total;
        u->data = u->origdata = data;
        if (data0)
            u->flags |= UMatData::USER_ALLOCATED;
        return u;
    }

    bool allocate(UMatData* u, AccessFlag, UMatUsageFlags) const CV_OVERRIDE { return u != nullptr; }

    void deallocate(UMatData* u) const CV_OVERRIDE
    {
        if (!u)
            return;
        CV_Assert(u->urefcount == 0 && u->refcount == 0);
        if (!(u->flags & UMatData::USER_ALLOCATED))
            giveBack(u->origdata);
        delete u;
    }

    size_t heldBytes() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return held_;
    }
    size_t limit() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return limit_;
    }
    void setLimit(size_t bytes)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        limit_ = bytes;
        trimTo(limit_);
    }

private:
    uchar* take(size_t bytes) const
    {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = free_.lower_bound(bytes);
            if (it != free_.end() && it->first - bytes <= bytes / 8)
            {
                uchar* p = it->second;
                held_ -= it->first;
                free_.erase(it);
                return p;
            }
            // No block fits: the free ones go back to the C library first, which can reuse
            // their memory for this request, so that a call needs no more memory than without
            // the pool.
            trimTo(0);
        }
        uchar* p = (uchar*)fastMalloc(bytes);
        std::lock_guard<std::mutex> lock(mutex_);
        capacity_[p] = bytes;
        return p;
    }

    void giveBack(uchar* p) const
    {
        std::unique_lock<std::mutex> lock(mutex_);
        const auto c = capacity_.find(p);
        CV_Assert(c != capacity_.end());
        const size_t bytes = c->second;
        if (held_ + bytes <= limit_)
        {
            free_.emplace(bytes, p);
            held_ += bytes;
            return;
        }
        capacity_.erase(c);
        lock.unlock();
        fastFree(p);
    }

    //! Frees free blocks, largest first, until they hold at most `bytes` (mutex held).
    void trimTo(size_t bytes) const
    {
        while (held_ > bytes && !free_.empty())
        {
            auto it = std::prev(free_.end());
            held_ -= it->first;
            capacity_.erase(it->second);
            fastFree(it->second);
            free_.erase(it);
        }
    }

    mutable std::mutex mutex_;
    size_t limit_;
    mutable size_t held_ = 0;
    mutable std::multimap<size_t, uchar*> free_;            //!< free blocks by capacity
    mutable std::unordered_map<uchar*, size_t> capacity_;   //!< every block the pool allocated
};

ScratchAllocator& pool()
{
    // Never destroyed: Mats of the pool may outlive static destruction (user-held results).
    static ScratchAllocator* p = new ScratchAllocator();
    return *p;
}

} // namespace

MatAllocator* scratchAllocator() { return &pool(); }

Mat scratchMat(size_t n, int type)
{
    CV_Assert(n >= 1 && n <= (size_t)INT_MAX);
    Mat m;
    m.allocator = scratchAllocator();
    m.create(1, (int)n, type);
    return m;
}

} // namespace impl

namespace stages {

size_t scratchPoolHeldBytes() { return impl::pool().heldBytes(); }
size_t scratchPoolLimit() { return impl::pool().limit(); }
void setScratchPoolLimit(size_t bytes) { impl::pool().setLimit(bytes); }

} // namespace stages
}} // namespace cv::trilateral
