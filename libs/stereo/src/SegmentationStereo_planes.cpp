// SegmentationStereo steps (i) bookkeeping, (iii) plane fits, (iv) added planes, (v) clustering and support.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "SegmentationStereoSteps.h"
#include "lsm/core/ParallelFor.h"

namespace lsm::stereo::ss
{
namespace
{
/** Adjacency from the 4-neighbour label changes: pairs bucketed by the smaller label, then counted. */
void buildAdjacency(const cv::Mat& labels, SegmentTable& t)
{
	std::vector<int> count(t.count + 1, 0);
	std::vector<std::pair<int, int>> pairs;
	pairs.reserve(static_cast<size_t>(t.width + t.height) * 16);
	for (int r = 0; r < t.height; ++r)
	{
		const int* l = labels.ptr<int>(r);
		const int* down = r + 1 < t.height ? labels.ptr<int>(r + 1) : nullptr;
		for (int c = 0; c < t.width; ++c)
		{
			if (c + 1 < t.width && l[c] != l[c + 1]) pairs.emplace_back(std::min(l[c], l[c + 1]), std::max(l[c], l[c + 1]));
			if (down && l[c] != down[c]) pairs.emplace_back(std::min(l[c], down[c]), std::max(l[c], down[c]));
		}
	}
	for (const auto& pr : pairs) ++count[pr.first + 1];
	for (int s = 0; s < t.count; ++s) count[s + 1] += count[s];
	std::vector<int> partner(pairs.size());
	std::vector<int> pos(count.begin(), count.end() - 1);
	for (const auto& pr : pairs) partner[pos[pr.first]++] = pr.second;
	t.adjacency.clear();
	for (int s = 0; s < t.count; ++s)
	{
		auto b = partner.begin() + count[s], e = partner.begin() + count[s + 1];
		std::sort(b, e);
		for (auto it = b; it != e;)
		{
			auto next = std::find_if(it, e, [&](int v) { return v != *it; });
			t.adjacency.push_back({s, *it, static_cast<double>(next - it)});
			it = next;
		}
	}
}

/** Disparity range of a plane over the rectangle [c0, c1] x [r0, r1] (extremes are at corners). */
void planeRange(const DisparityPlane& p, double c0, double c1, double r0, double r1, double& lo, double& hi)
{
	const double v[4] = {p.at(c0, r0), p.at(c1, r0), p.at(c0, r1), p.at(c1, r1)};
	lo = *std::min_element(v, v + 4);
	hi = *std::max_element(v, v + 4);
}

bool visibleSomewhere(const DisparityPlane& p, int width, int height, double max_disparity)
{
	double lo, hi;
	planeRange(p, 0, width - 1, 0, height - 1, lo, hi);
	return p.isFinite() && hi >= 0 && lo <= max_disparity;
}

/** Step 3's orientation test for a free vertical fit (Parameters::fit_facing_graze_deg): the plane
 * facing the camera (theta = gamma * the mean horizontal line of sight, one parameter) replaces a
 * fit that meets the line of sight at less than graze_deg unless the fit's robust cost is lower by
 * more than inlier_px^2 ln(samples). */
PlaneFit preferFacing(const std::vector<float>& g, const std::vector<float>& d, const PlaneFit& v, const PlaneFitSettings& fs, double graze_deg, uint32_t seed)
{
	double vx = 0, vy = 0;
	for (size_t i = 0; i + 2 < g.size(); i += 3) vx += g[i], vy += g[i + 1];
	const double n = std::hypot(vx, vy), tn = std::hypot(v.theta[0], v.theta[1]);
	if (!(n > 0) || !(tn > 0)) return v;
	vx /= n, vy /= n;
	// theta is the plane normal scaled (PlaneModels.h): |n . line of sight| = sin(angle to the plane)
	if (std::abs(v.theta[0] * vx + v.theta[1] * vy) / tn >= std::sin(graze_deg * M_PI / 180)) return v;
	std::vector<float> g1(g.size(), 0.0f);
	for (size_t i = 0; i + 2 < g.size(); i += 3) g1[i] = static_cast<float>(vx * g[i] + vy * g[i + 1]);
	const auto f = fitPlaneRobust(g1, d, {true, false, false}, fs, seed);
	if (!f || f->cost > v.cost + fs.inlier_px * fs.inlier_px * std::log(std::max<double>(2, d.size()))) return v;
	PlaneFit facing = *f;
	facing.theta = {f->theta[0] * vx, f->theta[0] * vy, 0.0};
	return facing;
}

/** The better of the robust fits of a segment's samples for the plane model. */
std::optional<Candidate> fitSamples(const std::vector<float>& g, const std::vector<float>& d, const PlaneBasis& basis, const PlaneFitSettings& fs,
									double facing_graze_deg, uint32_t seed)
{
	Candidate c;
	if (basis.isWorld())
	{
		const auto h = fitPlaneRobust(g, d, {false, false, true}, fs, seed);
		auto v = fitPlaneRobust(g, d, {true, true, false}, fs, seed + 1);
		if (v && facing_graze_deg > 0) v = preferFacing(g, d, *v, fs, facing_graze_deg, seed + 2);
		if (!h && !v) return std::nullopt;
		const bool useH = h && (!v || h->cost <= v->cost);
		const PlaneFit& f = useH ? *h : *v;
		c.kind = useH ? PlaneKind::Horizontal : PlaneKind::Vertical;
		c.world = basis.worldPlane(f.theta, c.kind);
		if (!c.world) return std::nullopt;
		c.disparity = basis.disparityPlane(f.theta);
		c.inliers = f.inliers;
	}
	else
	{
		auto f = fitPlaneRobust(g, d, {true, true, true}, fs, seed);
		if (!f) f = fitPlaneRobust(g, d, {false, false, true}, fs, seed + 1);  // degenerate shape: fronto-parallel
		if (!f) return std::nullopt;
		c.kind = PlaneKind::General;
		c.disparity = basis.disparityPlane(f->theta);
		c.inliers = f->inliers;
	}
	if (!c.disparity.isFinite()) return std::nullopt;
	return c;
}
}  // namespace

void buildSegmentTable(const cv::Mat& labels, int count, SegmentTable& t)
{
	t.width = labels.cols;
	t.height = labels.rows;
	t.count = count;
	t.offsets.assign(count + 1, 0);
	for (int r = 0; r < t.height; ++r)
	{
		const int* l = labels.ptr<int>(r);
		for (int c = 0; c < t.width; ++c) ++t.offsets[l[c] + 1];
	}
	for (int s = 0; s < count; ++s) t.offsets[s + 1] += t.offsets[s];
	const size_t n = static_cast<size_t>(t.width) * t.height;
	t.cols.resize(n);
	t.rows.resize(n);
	t.c_min.assign(count, t.width);
	t.c_max.assign(count, -1);
	t.r_min.assign(count, t.height);
	t.r_max.assign(count, -1);
	t.centroid_c.assign(count, 0);
	t.centroid_r.assign(count, 0);
	std::vector<int> pos(t.offsets.begin(), t.offsets.end() - 1);
	for (int r = 0; r < t.height; ++r)
	{
		const int* l = labels.ptr<int>(r);
		for (int c = 0; c < t.width; ++c)
		{
			const int s = l[c], i = pos[s]++;
			t.cols[i] = static_cast<int16_t>(c);
			t.rows[i] = static_cast<int16_t>(r);
			t.c_min[s] = std::min(t.c_min[s], c);
			t.c_max[s] = std::max(t.c_max[s], c);
			t.r_min[s] = std::min(t.r_min[s], r);
			t.r_max[s] = std::max(t.r_max[s], r);
			t.centroid_c[s] += c;
			t.centroid_r[s] += r;
		}
	}
	for (int s = 0; s < count; ++s)
	{
		const double sz = std::max(1, t.size(s));
		t.centroid_c[s] /= sz;
		t.centroid_r[s] /= sz;
	}
	buildAdjacency(labels, t);
}

std::vector<Candidate> fitSegmentPlanes(const SegmentTable& t, const cv::Mat& disparity, const PlaneBasis& basis, const Params& p)
{
	PlaneFitSettings fs;
	fs.inlier_px = p.fit_inlier_px;
	fs.ransac_iterations = p.fit_ransac_iterations;
	fs.irls_iterations = p.fit_irls_iterations;
	fs.min_points = p.fit_min_pixels;
	fs.min_inlier_fraction = p.fit_min_inlier_fraction;
	std::vector<Candidate> out(t.count);
	lsm::parallelFor(t.count, [&](int s) {
		std::vector<int> valid;
		for (int i = t.offsets[s]; i < t.offsets[s + 1]; ++i)
			if (disparity.at<float>(t.rows[i], t.cols[i]) > 0) valid.push_back(i);
		if (static_cast<int>(valid.size()) < p.fit_min_pixels) return;
		const size_t stride = (valid.size() + p.fit_max_samples - 1) / p.fit_max_samples;
		std::vector<float> g, d;
		for (size_t k = 0; k < valid.size(); k += stride)
		{
			const int i = valid[k];
			const auto f = basis.feature(t.cols[i], t.rows[i]);
			g.insert(g.end(), {static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2])});
			d.push_back(disparity.at<float>(t.rows[i], t.cols[i]));
		}
		auto c = fitSamples(g, d, basis, fs, p.fit_facing_graze_deg, static_cast<uint32_t>(s));
		if (!c) return;
		c->centroid_c = t.centroid_c[s];
		c->centroid_r = t.centroid_r[s];
		out[s] = *c;
	});
	return out;
}

std::vector<Candidate> presetPlanes(const PlaneBasis& basis, const Params& p, int width, int height, double max_disparity)
{
	std::vector<Candidate> out;
	Candidate c;
	c.centroid_c = 0.5 * (width - 1);
	c.centroid_r = 0.5 * (height - 1);
	if (basis.isWorld() && p.horizontal_step_m > 0)
	{
		const int n = static_cast<int>(std::floor((p.horizontal_max_m - p.horizontal_min_m) / p.horizontal_step_m + 1e-9)) + 1;
		for (int i = 0; i < n; ++i)
		{
			WorldPlane w;
			w.kind = PlaneKind::Horizontal;
			w.nz = 1;
			w.w = -(p.horizontal_min_m + i * p.horizontal_step_m);
			const auto d = basis.toDisparity(w);
			if (!d) continue;
			c.kind = PlaneKind::Horizontal;
			c.world = w;
			c.disparity = *d;
			out.push_back(c);
		}
	}
	if (!basis.isWorld() && p.fronto_step_px > 0)
	{
		for (double d = 0; d <= max_disparity + 1e-9; d += p.fronto_step_px)
		{
			c.kind = PlaneKind::General;
			c.disparity = DisparityPlane{0, 0, d};
			out.push_back(c);
		}
	}
	out.erase(std::remove_if(out.begin(), out.end(), [&](const Candidate& k) { return !visibleSomewhere(k.disparity, width, height, max_disparity); }),
			  out.end());
	return out;
}

std::vector<std::vector<int>> clusterPlanes(const std::vector<Candidate>& c, const Params& p)
{
	const double cos_tol = std::cos(p.cluster_angle_deg * M_PI / 180.0);
	auto similar = [&](const Candidate& a, const Candidate& b) {
		if (a.kind != b.kind) return false;
		if (a.kind == PlaneKind::Horizontal) return std::abs(a.world->w - b.world->w) <= p.cluster_height_m;
		if (a.kind == PlaneKind::Vertical)
			return a.world->nx * b.world->nx + a.world->ny * b.world->ny >= cos_tol && std::abs(a.world->w - b.world->w) <= p.cluster_distance_m;
		const auto& pa = a.disparity;
		const auto& pb = b.disparity;
		return std::abs(pa.a - pb.a) <= p.cluster_slope && std::abs(pa.b - pb.b) <= p.cluster_slope &&
			   std::abs(pa.at(a.centroid_c, a.centroid_r) - pb.at(a.centroid_c, a.centroid_r)) <= p.cluster_disparity_px &&
			   std::abs(pa.at(b.centroid_c, b.centroid_r) - pb.at(b.centroid_c, b.centroid_r)) <= p.cluster_disparity_px;
	};
	std::vector<int> order(c.size());
	std::iota(order.begin(), order.end(), 0);
	std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return c[i].support != c[j].support ? c[i].support > c[j].support : c[i].inliers > c[j].inliers; });
	std::vector<std::vector<int>> clusters;
	for (int i : order)
	{
		auto it = std::find_if(clusters.begin(), clusters.end(), [&](const std::vector<int>& cl) { return similar(c[cl.front()], c[i]); });
		if (it == clusters.end())
			clusters.push_back({i});
		else
			it->push_back(i);
	}
	return clusters;
}

int planeSupport(const DisparityPlane& plane, const cv::Mat& left, const cv::Mat& right, const CostModel& cost, double threshold, int step)
{
	int n = 0;
	for (int r = step / 2; r < left.rows; r += step)
	{
		const uint8_t* l = left.ptr<uint8_t>(r);
		const uint8_t* rr = right.ptr<uint8_t>(r);
		for (int c = step / 2; c < left.cols; c += step)
		{
			const float d = static_cast<float>(plane.at(c, r));
			if (!(d >= 0.0f) || d > cost.max_disparity || static_cast<float>(c) - d < 0.0f) continue;
			n += cost.pixel(l, rr, c, d) < threshold;
		}
	}
	return n;
}

std::vector<std::vector<int>> localLabels(const SegmentTable& t, const std::vector<int>& plane_of_segment, const std::vector<Candidate>& planes,
										  int rings, int top_support)
{
	std::vector<std::vector<int>> nbrs(t.count);
	for (const auto& e : t.adjacency)
	{
		nbrs[e.a].push_back(e.b);
		nbrs[e.b].push_back(e.a);
	}
	std::vector<int> order(planes.size());
	std::iota(order.begin(), order.end(), 0);
	std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return planes[i].support > planes[j].support; });
	order.resize(std::min<size_t>(order.size(), static_cast<size_t>(top_support)));
	std::vector<std::vector<int>> out(t.count);
	lsm::parallelFor(t.count, [&](int s) {
		std::vector<int> ring{s}, seen{s}, next;
		auto& labels = out[s];
		labels = order;
		for (int k = 0; k <= rings; ++k)
		{
			next.clear();
			for (int v : ring)
			{
				if (plane_of_segment[v] >= 0) labels.push_back(plane_of_segment[v]);
				if (k < rings)
					for (int u : nbrs[v])
						if (std::find(seen.begin(), seen.end(), u) == seen.end()) seen.push_back(u), next.push_back(u);
			}
			ring.swap(next);
		}
		std::sort(labels.begin(), labels.end());
		labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
	});
	return out;
}

std::vector<double> segmentCosts(const SegmentTable& t, const std::vector<Candidate>& planes, const cv::Mat& left, const cv::Mat& right,
								 const cv::Mat& initial, const CostModel& cost, int sample_step, const std::vector<std::vector<int>>* labels_of_segment)
{
	const int L = static_cast<int>(planes.size());
	const bool use_initial = cost.initial_weight > 0;
	const float initial_max = cost.initial_weight * cost.initial_truncation_px;
	std::vector<double> C(static_cast<size_t>(t.count) * L, 0.0);
	lsm::parallelFor(t.count, [&](int s) {
		const int n = t.size(s);
		if (n == 0) return;
		// the cost of a plane that is invalid (d < 0 or > max) on every pixel: the largest a pixel can cost
		int samples = 0;
		double worst = 0;
		for (int i = t.offsets[s]; i < t.offsets[s + 1]; i += sample_step, ++samples)
			worst += cost.truncation + (use_initial && initial.at<float>(t.rows[i], t.cols[i]) >= 0 ? initial_max : 0.0f);
		const double scale = static_cast<double>(n) / samples;
		worst *= scale;
		std::vector<int> all;
		if (labels_of_segment)
			std::fill(C.begin() + static_cast<size_t>(s) * L, C.begin() + static_cast<size_t>(s + 1) * L, worst);
		else
			all.resize(L), std::iota(all.begin(), all.end(), 0);
		for (int k : labels_of_segment ? (*labels_of_segment)[s] : all)
		{
			const DisparityPlane& P = planes[k].disparity;
			double lo, hi;
			planeRange(P, t.c_min[s], t.c_max[s], t.r_min[s], t.r_max[s], lo, hi);
			double& out = C[static_cast<size_t>(s) * L + k];
			if (hi < 0 || lo > cost.max_disparity)
			{
				out = worst;
				continue;
			}
			if (!use_initial && lo >= 0 && hi <= cost.max_disparity && t.c_max[s] - lo < 0)
			{
				out = n * static_cast<double>(cost.outside);
				continue;
			}
			const float a = static_cast<float>(P.a), b = static_cast<float>(P.b), e = static_cast<float>(P.e);
			double sum = 0;
			for (int i = t.offsets[s]; i < t.offsets[s + 1]; i += sample_step)
			{
				const int c = t.cols[i], r = t.rows[i];
				const float d = a * c + b * r + e;
				sum += cost.pixel(left.ptr<uint8_t>(r), right.ptr<uint8_t>(r), c, d);
				if (!use_initial) continue;
				const float d0 = initial.at<float>(r, c);
				if (d0 >= 0) sum += cost.initialTerm(d, d0);
			}
			out = sum * scale;
		}
	});
	return C;
}

}  // namespace lsm::stereo::ss
