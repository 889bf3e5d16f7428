// Greedy label placement: candidate spots around each body, nearest first, checked against a bucket grid.
#include "render/label_layout.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::render {

namespace {

constexpr float kBucketPixels = 64;
// Candidate spots: the label moved by up to kSideSteps half-widths sideways and kUpDownSteps heights
// up or down from its first choice. Beyond that a leader line would be harder to follow than a label
// left out.
constexpr int kSideSteps = 2;
constexpr int kUpDownSteps = 3;
constexpr float kGap = 1;     // pixels between a label and its own body
constexpr float kSpacing = 3;  // pixels kept free between two labels, so that two never read as one

/// The boxes placed so far, bucketed by the grid cells they cover.
class Buckets {
public:
    explicit Buckets(const LabelBox& area)
        : area_(area),
          cols_(std::max(1, static_cast<int>(std::ceil((area.x1 - area.x0) / kBucketPixels)))),
          rows_(std::max(1, static_cast<int>(std::ceil((area.y1 - area.y0) / kBucketPixels)))),
          cells_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_)) {}

    void add(const LabelBox& b) {
        const std::size_t index = boxes_.size();
        boxes_.push_back(b);
        forCells(b, [&](std::vector<std::size_t>& cell) {
            cell.push_back(index);
            return true;
        });
    }
    /// No box placed so far comes within kSpacing of `b`.
    bool free(const LabelBox& b) {
        const LabelBox near{b.x0 - kSpacing, b.y0 - kSpacing, b.x1 + kSpacing, b.y1 + kSpacing};
        return forCells(near, [&](std::vector<std::size_t>& cell) {
            return std::none_of(cell.begin(), cell.end(), [&](std::size_t i) { return boxes_[i].overlaps(near); });
        });
    }

private:
    template <class F>
    bool forCells(const LabelBox& b, F&& f) {
        const int c0 = std::clamp(static_cast<int>((b.x0 - area_.x0) / kBucketPixels), 0, cols_ - 1);
        const int c1 = std::clamp(static_cast<int>((b.x1 - area_.x0) / kBucketPixels), 0, cols_ - 1);
        const int r0 = std::clamp(static_cast<int>((b.y0 - area_.y0) / kBucketPixels), 0, rows_ - 1);
        const int r1 = std::clamp(static_cast<int>((b.y1 - area_.y0) / kBucketPixels), 0, rows_ - 1);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c)
                if (!f(cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(c)])) return false;
        return true;
    }

    LabelBox area_;
    int cols_, rows_;
    std::vector<LabelBox> boxes_;
    std::vector<std::vector<std::size_t>> cells_;
};

struct Offset {
    float dx, dy;
};

/// The spots to try for one label, nearest its first choice first; above before below, left before right.
std::vector<Offset> candidates(float width, float height) {
    std::vector<Offset> out;
    for (int j = -kUpDownSteps; j <= kUpDownSteps; ++j)
        for (int i = -kSideSteps; i <= kSideSteps; ++i)
            out.push_back({static_cast<float>(i) * (width * 0.5f + kSpacing), static_cast<float>(j) * (height + kSpacing)});
    std::stable_sort(out.begin(), out.end(), [](const Offset& a, const Offset& b) {
        const float da = a.dx * a.dx + a.dy * a.dy, db = b.dx * b.dx + b.dy * b.dy;
        if (da != db) return da < db;
        if (a.dy != b.dy) return a.dy < b.dy;
        return a.dx < b.dx;
    });
    return out;
}

}  // namespace

std::vector<CalloutPlacement> layoutCallouts(const std::vector<CalloutRequest>& requests, const std::vector<LabelBox>& taken,
                                             const LabelBox& area) {
    Buckets placed(area);
    for (const LabelBox& t : taken) placed.add(t);
    std::vector<CalloutPlacement> out(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) {
        const CalloutRequest& q = requests[k];
        // First choice: centred right above the body.
        const float x = std::floor(q.centre.x - q.width * 0.5f), y = std::floor(q.centre.y - q.bodyRadius - kGap - q.height);
        const LabelBox body{q.centre.x - q.bodyRadius, q.centre.y - q.bodyRadius, q.centre.x + q.bodyRadius, q.centre.y + q.bodyRadius};
        for (const Offset& o : candidates(q.width, q.height)) {
            const LabelBox b{x + o.dx, y + o.dy, x + o.dx + q.width, y + o.dy + q.height};
            if (!b.inside(area) || b.overlaps(body) || !placed.free(b)) continue;
            placed.add(b);
            out[k] = {true, o.dx != 0 || o.dy != 0, b};
            break;
        }
    }
    return out;
}

}  // namespace deixis::render
