// SegmentationStereo: the per-frame orchestration of steps (i)-(vi) and the outputs.
#include "lsm/stereo/SegmentationStereo.h"

#include <chrono>
#include <future>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "SegmentationStereoSteps.h"
#include "lsm/core/ParallelFor.h"
#include "lsm/stereo/GraphSegmenter.h"

namespace lsm::stereo
{
namespace
{
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/** Fraction of the pixels of segment s with a valid initial disparity. */
double validFraction(const ss::SegmentTable& t, const cv::Mat& disparity, int s)
{
	int valid = 0;
	for (int i = t.offsets[s]; i < t.offsets[s + 1]; ++i) valid += disparity.at<float>(t.rows[i], t.cols[i]) >= 0;
	return t.size(s) > 0 ? static_cast<double>(valid) / t.size(s) : 0.0;
}

cv::Mat asBgr(const cv::Mat& img)
{
	if (img.channels() == 3) return img;
	cv::Mat out;
	cv::cvtColor(img, out, cv::COLOR_GRAY2BGR);
	return out;
}
}  // namespace

struct SegmentationStereo::Impl
{
	GraphSegmenter segmenter;
	ss::SegmentTable table;	 //!< segments of the current frame
	ss::CostModel cost;	 //!< matching-cost settings of the current frame
	explicit Impl(const Parameters& p)
		: segmenter(p.segmenter == "own" ? GraphSegmenter::Backend::Own : GraphSegmenter::Backend::XImgProc, p.seg_sigma, p.seg_k, p.seg_min_size)
	{
	}
};

SegmentationStereo::SegmentationStereo(const Parameters& p, std::unique_ptr<DisparityAlgorithm> initial) : p_(p), initial_(std::move(initial))
{
	p_.validate();
	if (!initial_) throw std::invalid_argument("SegmentationStereo: no initial disparity method");
	impl_ = std::make_unique<Impl>(p_);
}

SegmentationStereo::~SegmentationStereo() = default;

void SegmentationStereo::setRig(const StereoRig& rig)
{
	PlaneBasis check(rig);	// throws for an unusable rig
	rig_ = rig;
	initial_->setRig(rig);
}

void SegmentationStereo::checkInput(const cv::Mat& left, const cv::Mat& right) const
{
	if (left.empty() || right.empty() || left.size() != right.size() || left.type() != right.type() || (left.type() != CV_8UC3 && left.type() != CV_8UC1))
		throw std::invalid_argument("SegmentationStereo: need two non-empty 8-bit images (BGR or grey) of one size and type");
	if (p_.worldModel() && !rig_)
		throw std::invalid_argument("SegmentationStereo: plane_model = world needs the stereo rig (call setRig() before compute())");
	if (p_.worldModel() && rig_->width > 0 && (rig_->width != left.cols || rig_->height != left.rows))
		throw std::invalid_argument("SegmentationStereo: image " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " does not match the rig " +
									std::to_string(rig_->width) + "x" + std::to_string(rig_->height));
}

void SegmentationStereo::compute(const cv::Mat& left_in, const cv::Mat& right_in, cv::Mat& disparity_px)
{
	checkInput(left_in, right_in);
	const auto t_start = Clock::now();
	times_ = StepTimes();
	const cv::Mat left = asBgr(left_in), right = asBgr(right_in);

	// (i) segmentation in a second thread while (ii) the initial disparity runs here
	auto seg = std::async(std::launch::async, [&] {
		const auto t0 = Clock::now();
		const int n = impl_->segmenter.segment(left, labels_);
		times_.segmentation_ms = msSince(t0);
		return n;
	});
	{
		const auto t0 = Clock::now();
		initial_->compute(left_in, right_in, initial_disp_);
		times_.initial_disparity_ms = msSince(t0);
	}
	const int nseg = seg.get();
	const auto t0 = Clock::now();
	ss::buildSegmentTable(labels_, nseg, impl_->table);
	times_.segments_ms = msSince(t0);
	times_.segments = nseg;

	auto& cost = impl_->cost;
	cost.truncation = static_cast<float>(p_.cost_truncation);
	cost.outside = static_cast<float>(p_.outside_cost);
	cost.max_disparity = static_cast<float>(initial_->maxDisparityPx());
	cost.width = left.cols;
	cost.initial_weight = static_cast<float>(p_.initial_weight);
	cost.initial_truncation_px = static_cast<float>(p_.initial_truncation_px);
	const auto plane_of_segment = buildPlaneSet(left, right);
	const auto label_of = labelSegments(left, right, plane_of_segment);
	writeOutputs(label_of, left, right, disparity_px);
	times_.total_ms = msSince(t_start);
}

std::vector<int> SegmentationStereo::buildPlaneSet(const cv::Mat& left, const cv::Mat& right)
{
	// (iii) per-segment fits, (iv) added planes
	auto t0 = Clock::now();
	const auto& table = impl_->table;
	const PlaneBasis basis = p_.worldModel() ? PlaneBasis(*rig_) : PlaneBasis(left.cols, left.rows);
	std::vector<Candidate> candidates;
	std::vector<int> source;  // segment of each fitted candidate
	{
		const auto fits = ss::fitSegmentPlanes(table, initial_disp_, basis, p_);
		for (int s = 0; s < table.count; ++s)
			if (fits[s].kind != PlaneKind::None) candidates.push_back(fits[s]), source.push_back(s);
	}
	times_.fitted = static_cast<int>(candidates.size());
	if (times_.fitted > 0)
		for (auto& c : ss::presetPlanes(basis, p_, left.cols, left.rows, impl_->cost.max_disparity)) candidates.push_back(c);
	times_.candidates = static_cast<int>(candidates.size());
	times_.plane_fit_ms = msSince(t0);

	// (v) support, clusters, the best plane of each cluster
	t0 = Clock::now();
	lsm::parallelFor(static_cast<int>(candidates.size()), [&](int i) {
		auto& c = candidates[i];
		c.support = ss::planeSupport(c.disparity, left, right, impl_->cost, p_.support_threshold, p_.support_step_px);
	});
	planes_.clear();
	std::vector<int> plane_of_segment(table.count, -1);
	for (const auto& cl : ss::clusterPlanes(candidates, p_))
	{
		for (int i : cl)
			if (i < static_cast<int>(source.size())) plane_of_segment[source[i]] = static_cast<int>(planes_.size());
		planes_.push_back(candidates[cl.front()]);
	}
	times_.planes = static_cast<int>(planes_.size());
	times_.clustering_support_ms = msSince(t0);
	return plane_of_segment;
}

std::vector<int> SegmentationStereo::labelSegments(const cv::Mat& left, const cv::Mat& right, const std::vector<int>& plane_of_segment)
{
	const auto& table = impl_->table;
	if (planes_.empty()) return std::vector<int>(table.count, -1);
	auto t0 = Clock::now();
	LabelGraph g;
	g.num_nodes = table.count;
	g.num_labels = static_cast<int>(planes_.size());
	std::vector<std::vector<int>> local, label_nodes;
	if (p_.label_rings > 0)
	{
		local = ss::localLabels(table, plane_of_segment, planes_, p_.label_rings, p_.label_top_support);
		label_nodes.resize(planes_.size());
		for (int s = 0; s < table.count; ++s)
			for (int l : local[s]) label_nodes[l].push_back(s);
	}
	g.unary = ss::segmentCosts(table, planes_, left, right, initial_disp_, impl_->cost, p_.cost_sample_step, local.empty() ? nullptr : &local);
	g.edges = table.adjacency;
	for (auto& e : g.edges) e.weight *= p_.smoothness_weight;
	times_.cost_ms = msSince(t0);
	t0 = Clock::now();
	auto label_of = unaryArgmin(g);
	times_.expansion_moves = alphaExpansion(g, label_of, p_.max_expansion_cycles, label_nodes).moves;
	times_.graph_cut_ms = msSince(t0);
	return label_of;
}

void SegmentationStereo::writeOutputs(const std::vector<int>& label_of, const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity_px)
{
	auto t0 = Clock::now();
	const auto& table = impl_->table;
	const int W = labels_.cols, H = labels_.rows;
	const double max_d = impl_->cost.max_disparity;
	segment_planes_.assign(table.count, SegmentPlane());
	const bool view_gate = p_.min_view_angle_deg > 0 && p_.worldModel() && rig_;
	const std::optional<PlaneBasis> basis = view_gate ? std::optional<PlaneBasis>(PlaneBasis(*rig_)) : std::nullopt;
	const double min_sin = std::sin(p_.min_view_angle_deg * M_PI / 180.0);
	for (int s = 0; s < table.count; ++s)
		if (label_of[s] >= 0 && (p_.min_valid_fraction <= 0 || validFraction(table, initial_disp_, s) >= p_.min_valid_fraction))
		{
			const auto& c = planes_[label_of[s]];
			if (basis && c.kind == PlaneKind::Vertical && c.world)
			{
				// sin of the angle between the line of sight (robot-frame ray of the centroid) and the plane
				const auto g = basis->feature(table.centroid_c[s], table.centroid_r[s]);
				const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
				const double sin_view = n > 0 ? std::abs(c.world->nx * g[0] + c.world->ny * g[1] + c.world->nz * g[2]) / n : 0.0;
				if (sin_view < min_sin) continue;  // grazing: no estimate
			}
			segment_planes_[s] = {c.kind, c.disparity, c.world};
		}
	{
		const auto t1 = Clock::now();
		ss::refineBoundaries(labels_, segment_planes_, left, right, initial_disp_, impl_->cost, p_.refine_band_px, p_.refine_radius_px,
							 p_.refine_step_px, p_.refine_colour_sigma, source_);
		times_.refine_ms = msSince(t1);
	}
	disparity_px.create(H, W, CV_32FC1);
	kind_mask_.create(H, W, CV_8UC1);
	lsm::parallelFor(H, [&](int r) {
		const int* l = source_.ptr<int>(r);
		float* d = disparity_px.ptr<float>(r);
		uint8_t* k = kind_mask_.ptr<uint8_t>(r);
		for (int c = 0; c < W; ++c)
		{
			const auto& sp = segment_planes_[l[c]];
			const double v = sp.kind == PlaneKind::None ? -1.0 : sp.disparity.at(c, r);
			const bool ok = v >= 0 && v <= max_d;
			d[c] = ok ? static_cast<float>(v) : kInvalidDisparity;
			k[c] = ok ? static_cast<uint8_t>(sp.kind) : 0;
		}
	});
	times_.output_ms = msSince(t0) - times_.refine_ms;
}

}  // namespace lsm::stereo
