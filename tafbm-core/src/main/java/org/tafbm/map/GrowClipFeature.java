package org.tafbm.map;

import java.util.Optional;
import java.util.concurrent.atomic.AtomicLong;
import org.locationtech.jts.algorithm.RobustLineIntersector;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryComponentFilter;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.util.PolygonExtracter;
import org.locationtech.jts.noding.IntersectionAdder;
import org.locationtech.jts.noding.MCIndexNoder;
import org.locationtech.jts.operation.buffer.BufferOp;
import org.locationtech.jts.operation.buffer.BufferParameters;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.locationtech.jts.operation.valid.IsValidOp;

/**
 * n:1 aggregation (and 1:n split) by growing inside the block and shrinking outside it: with U the union of the
 * detailed shapes, B the generalized one and t = 1 − g,
 * <pre>  A(t) = (B ∩ mitreBuffer(U, r(t))) ∪ (U ∩ mitreBuffer(B, s(t)))</pre>
 * with r rising from 0 to h(B, U) and s falling from h(U, B) to 0 (h the directed Hausdorff distance). At t = 0
 * the second part is U, so A = U; at t = 1 the first is B, so A = B. In between the members grow towards each
 * other only where the block is, while what the block does not keep recedes into the block; a point of B ∖ U
 * joins once and a point of U ∖ B leaves once, so the drawn area changes by exactly area(U Δ B) in all, never
 * more. r(t) and s(t) are chosen at plan time so that the area gained and the area lost each run linearly in t
 * (piecewise linear between {@value #SAMPLES} samples), so the change is even over g. This is the grow-and-clip
 * formulation of the whole-map issue, made monotone: the plain form mitreBuffer(U, t·h(B, U)) ∩
 * mitreBuffer(B, (1 − t)·h(U, B)) draws a fringe outside both ends that comes and goes (on the bundled map 175
 * of 1,320 n:1 steps moved more than five times the even rate; this form: see the tests).
 *
 * <p>Buffers with mitre joins (limit {@link #MITRE_LIMIT} &gt; √2) keep right corners right; intersections and
 * unions of rectilinear shapes of one orientation are rectilinear: where members and block are parallel, every
 * intermediate outline is rectilinear. Where they are not, corners turn oblique. The parts are drawn as one
 * feature: a MultiPolygon while apart, one Polygon once they touch, so no outline is drawn inside the block.
 * Overlay results are valid; each is still checked, and an invalid one (none on the bundled map) is replaced
 * by the nearer end and reported as {@code fallback:invalid-intermediate}.
 *
 * <p>Courtyards with several gates (a yard between members, the gaps between them its gates, that the block
 * closes with the yard as its hole): a point joins only inside B, so the block's hole is never entered and the
 * share of it left open only rises (members standing in it recede); the members join gate by gate, narrowest
 * first, and the yard is enclosed once, when the last gate closes (before g = 0 where the block reaches beyond
 * the members elsewhere), and stays so (CourtyardGatesTest, and 40 random courtyards in MapPropertiesTest). Points
 * join in order of their distance to U and leave in order of their distance to B, an order that knows nothing of
 * topology: where a gap is narrower at its mouth than inside (a gate with pilasters at both ends, a notch the
 * block fills), growth seals the mouth first and the space behind it is a hole until it has filled in; a piece of
 * U ∖ B whose neck is farther from B than its end recedes for a while as an island. Both are continuous in area
 * but change the hole or part count back and forth: on 23 of the bundled map's 66 groups (g step 0.01), the
 * largest such hole 232 m² on 416819752's group at g = 0.63, the largest island 23 m².
 *
 * <p>Cost per evaluation: two buffers and three overlays, O(n log n) in the group's vertices; the plan holds
 * the {@value #SAMPLES} + 1 samples of each parameter. Where nothing is gained (B ⊆ U) or nothing lost (U ⊆ B),
 * that side's radius is the same for every g in (0, 1): its buffer and overlay are made once at plan time and
 * reused for that radius only (the result is the same to the bit; 4 of the 66 groups of the bundled map).
 *
 * <p><b>Checked fast intersections.</b> An evaluation's two intersections are first computed as OverlayNGRobust's
 * first attempt computes them, OverlayNG in floating precision with an {@code MCIndexNoder} and an
 * {@code IntersectionAdder}, but without the {@code ValidatingNoder} around it (JTS 1.20
 * {@code EdgeNodingBuilder.createFloatingPrecisionNoder}; the validator only checks the noded substrings and
 * throws if two still cross, it does not change them). Where the validated noding would have passed, the result
 * is therefore the same to the bit. Where it would have failed (OverlayNGRobust then snaps, which changes the
 * result), an unvalidated noding can be wrong without an exception, so each fast result is checked against what
 * the plan knows, and replaced by OverlayNGRobust's result when it throws or fails the check
 * ({@link #robustRetries()} counts them): B ∩ mitreBuffer(U, r) must have an area between the plan-time samples
 * of the area curve that bracket r (the area only grows with r, as the buffers nest), within
 * {@value #AREA_TOLERANCE} of area(U) + area(B); likewise U ∩ mitreBuffer(B, s) between the samples bracketing
 * s. That catches a dropped or doubled face larger than the bracket's spread, not a sliver; so the check does
 * not bound the result tightly, and on the bundled map the results are the robust ones to the bit at every g
 * tested (MapPlanDigest, GrowClipExactnessTest), with retries only at the ends (t = 1), where the noding
 * fails. The union stays OverlayNGRobust's: grown and kept share boundary along U ∩ B, computed by two
 * overlays to slightly different bits, and there floating noding does fail: at t = 1 (g = 1e-20) the
 * unvalidated union of 6 of the bundled map's 66 groups is valid but not the robust one, 2 by 15.5 and 29.3 m²,
 * 4 by 1e-9 to 2e-8 m² of symmetric difference at areas equal to 1.2e-8 m², which no area check could tell.
 * With the fast intersections an evaluation takes 0.71 of the time of the robust one on the bundled map's
 * groups (thread CPU, both in one JVM).
 */
final class GrowClipFeature implements FeaturePlan {
    /** Mitre limit of both buffers: above √2 so that a right angle keeps its corner (Peng &amp; Touya use 1.5). */
    static final double MITRE_LIMIT = 2.0;
    static final GeometryFactory FACTORY = new GeometryFactory();
    private static final BufferParameters MITRE = mitre();

    /** Samples of r and s at plan time, for the even-area parametrisation. */
    static final int SAMPLES = 16;
    /**
     * The slack of the fast intersections' area checks, relative to area(U) + area(B): overlays' areas agree to
     * far less (area(A) = area(grown) + area(kept) − area(U ∩ B), exact in the plane, holds to 1.6e-11 of it on
     * the bundled map's 66 groups at g = 0.01, ..., 0.99).
     */
    static final double AREA_TOLERANCE = 1e-9;
    /** Fast intersections that threw or failed their check, recomputed robustly (all plans, since loaded). */
    private static final AtomicLong ROBUST_RETRIES = new AtomicLong();

    private final MapRelation relation;
    private final Geometry union;
    private final Geometry block;
    private final double growth;
    private final double closing;
    private final double[] gained;
    private final double[] lost;
    /** area(U ∩ B) and area(U) as the plan's robust overlays give them, and the checks' slack in m². */
    private final double common;
    private final double unionArea;
    private final double slack;
    /** B ∩ mitreBuffer(U, r) made at plan time where every g in (0, 1) gives one r (nothing gained), else null. */
    private final Fixed grownFixed;
    /** U ∩ mitreBuffer(B, s) made at plan time where every g in (0, 1) gives one s (nothing lost), else null. */
    private final Fixed keptFixed;
    private final String status;

    GrowClipFeature(MapRelation relation, Geometry union, Geometry block, String status) {
        this.relation = relation;
        this.status = status;
        this.union = union;
        this.block = block;
        this.growth = DirectedHausdorff.upperBound(block, union);
        this.closing = DirectedHausdorff.upperBound(union, block);
        this.gained = new double[SAMPLES + 1];
        this.lost = new double[SAMPLES + 1];
        this.common = inside(0).getArea();
        this.unionArea = union.getArea();
        this.slack = AREA_TOLERANCE * (unionArea + block.getArea());
        for (int i = 0; i <= SAMPLES; i++) {
            double f = i / (double) SAMPLES;
            // gained[i]: the area of B ∖ U joined once r has risen to f·h(B, U)
            gained[i] = i == 0 ? 0 : inside(f * growth).getArea() - common;
            // lost[i]: the area of U gone once s has fallen to (1 − f)·h(U, B)
            lost[i] = unionArea - outside((1 - f) * closing).getArea();
        }
        monotone(gained);
        monotone(lost);
        // a flat area curve (last sample ≤ 0) makes inverse() the same for every t in (0, 1): one overlay serves
        // them all. It is reused only for the very radius it was made with, so the result cannot change.
        this.grownFixed = gained[SAMPLES] <= 0 ? fixed(growRadius(0.5), true) : null;
        this.keptFixed = lost[SAMPLES] <= 0 ? fixed(closeRadius(0.5), false) : null;
    }

    /** An overlay made at plan time for one radius: shared read-only by every evaluation at that radius. */
    private record Fixed(double radius, Geometry shape) {
        /** Whether r is this radius to the bit (0.0 and −0.0 differ). */
        boolean isAt(double r) {
            return Double.doubleToRawLongBits(r) == Double.doubleToRawLongBits(radius);
        }
    }

    private Fixed fixed(double r, boolean grown) {
        Geometry shape = grown ? inside(r) : outside(r);
        // fill the envelope caches of the shape and its rings now, so that evaluations on other threads only read
        shape.apply((GeometryComponentFilter) Geometry::getEnvelopeInternal);
        return new Fixed(r, shape);
    }

    /** r(t): the radius the members grow by inside the block, even in area gained. */
    double growRadius(double t) {
        return inverse(gained, t) * growth;
    }

    /** s(t): the radius of the block's buffer that clips the members, even in area lost. */
    double closeRadius(double t) {
        return (1 - inverse(lost, t)) * closing;
    }

    /** B ∩ mitreBuffer(U, r): the plan-time overlay if it was made for this very r, else a new one. */
    Geometry grown(double r) {
        return grownFixed != null && grownFixed.isAt(r) ? grownFixed.shape() : inside(r);
    }

    /** U ∩ mitreBuffer(B, s): the plan-time overlay if it was made for this very s, else a new one. */
    Geometry kept(double s) {
        return keptFixed != null && keptFixed.isAt(s) ? keptFixed.shape() : outside(s);
    }

    /**
     * {@link #grown} at r = f · h(B, U) for an evaluation: the plan-time overlay, or the fast one if its area lies
     * in the bracket of the samples around f, else the robust one (see the class doc).
     */
    private Geometry grownAt(double f, double r) {
        int i = below(f);
        return checkedAt(grownFixed, r, union, block, common + gained[i], common + gained[Math.min(i + 1, SAMPLES)]);
    }

    /** {@link #kept} at s = (1 − f) · h(U, B) for an evaluation, checked as {@link #grownAt}. */
    private Geometry keptAt(double f, double s) {
        int i = below(f);
        return checkedAt(keptFixed, s, block, union, unionArea - lost[Math.min(i + 1, SAMPLES)], unionArea - lost[i]);
    }

    /**
     * clipped ∩ mitreBuffer(buffered, d): the fixed shape where it holds at d, else the fast intersection where its
     * area lies in [low, high] (with the slack), else the robust one (counted).
     */
    private Geometry checkedAt(Fixed fixed, double d, Geometry buffered, Geometry clipped, double low, double high) {
        if (fixed != null && fixed.isAt(d)) {
            return fixed.shape();
        }
        Geometry buffer = BufferOp.bufferOp(buffered, d, MITRE);
        Geometry fast = fast(clipped, buffer, OverlayNG.INTERSECTION);
        if (fast != null && within(fast.getArea(), low, high)) {
            return fast;
        }
        ROBUST_RETRIES.incrementAndGet();
        return OverlayNGRobust.overlay(clipped, buffer, OverlayNG.INTERSECTION);
    }

    /** The sample at or below fraction f of the parameter's range. */
    private static int below(double f) {
        return Math.max(0, Math.min(SAMPLES, (int) Math.floor(f * SAMPLES)));
    }

    private boolean within(double area, double low, double high) {
        return area >= low - slack && area <= high + slack;
    }

    /**
     * OverlayNG as OverlayNGRobust tries it first (the factory's floating precision model; EdgeNodingBuilder's
     * floating noder: MCIndexNoder, IntersectionAdder, RobustLineIntersector), without the noding validation;
     * null if it throws. A new noder per call: noders hold state.
     */
    private static Geometry fast(Geometry a, Geometry b, int op) {
        try {
            MCIndexNoder noder = new MCIndexNoder();
            noder.setSegmentIntersector(new IntersectionAdder(new RobustLineIntersector()));
            return OverlayNG.overlay(a, b, op, a.getFactory().getPrecisionModel(), noder);
        } catch (RuntimeException e) {
            return null; // a noding or topology failure: the robust overlay decides
        }
    }

    /** How many fast intersections threw or failed their check and were recomputed robustly (all plans; tests). */
    static long robustRetries() {
        return ROBUST_RETRIES.get();
    }

    /** Sampled areas can dip by rounding: make them non-decreasing so the inverse is defined. */
    private static void monotone(double[] v) {
        for (int i = 1; i < v.length; i++) {
            v[i] = Math.max(v[i], v[i - 1]);
        }
    }

    private Geometry inside(double r) {
        return OverlayNGRobust.overlay(block, BufferOp.bufferOp(union, r, MITRE), OverlayNG.INTERSECTION);
    }

    private Geometry outside(double s) {
        return OverlayNGRobust.overlay(union, BufferOp.bufferOp(block, s, MITRE), OverlayNG.INTERSECTION);
    }

    /**
     * The fraction f ∈ [0, 1] of the parameter's range at which the sampled area reaches share t of its last
     * sample, linear between samples.
     */
    static double inverse(double[] area, double t) {
        double target = t * area[area.length - 1];
        for (int i = 1; i < area.length; i++) {
            if (area[i] >= target) {
                double span = area[i] - area[i - 1];
                double within = span > 0 ? (target - area[i - 1]) / span : 0;
                return (i - 1 + within) / (area.length - 1);
            }
        }
        return 1;
    }

    private static BufferParameters mitre() {
        BufferParameters p = new BufferParameters();
        p.setJoinStyle(BufferParameters.JOIN_MITRE);
        p.setMitreLimit(MITRE_LIMIT);
        return p;
    }

    /** U: the union of the detailed side (read-only). */
    Geometry union() {
        return union;
    }

    /** B: the generalized side (read-only). */
    Geometry block() {
        return block;
    }

    /** How many of the two overlays are made at plan time (0, 1 or 2). */
    int planTimeOverlays() {
        return (grownFixed != null ? 1 : 0) + (keptFixed != null ? 1 : 0);
    }

    /** h(B, U) bound: how far the members grow. */
    double growth() {
        return growth;
    }

    /** h(U, B) bound: how far the block's outline starts outside the members. */
    double closing() {
        return closing;
    }

    @Override
    public MapRelation relation() {
        return relation;
    }

    @Override
    public Optional<MorphedFeature> evaluate(double g) {
        FeaturePlan.checkG(g);
        if (g == 1) {
            return Optional.of(new MorphedFeature(relation, g, union.copy(), status));
        }
        if (g == 0) {
            return Optional.of(new MorphedFeature(relation, g, block.copy(), status));
        }
        double t = 1 - g;
        double fg = inverse(gained, t); // growRadius(t) and closeRadius(t), with the fractions for the checks
        double fk = inverse(lost, t);
        Geometry grown = grownAt(fg, fg * growth);
        Geometry kept = keptAt(fk, (1 - fk) * closing);
        // the union stays OverlayNGRobust's: grown and kept share boundary along U ∩ B, computed by two overlays
        // to slightly different bits, the near-coincident edges on which floating noding fails (see the class doc)
        Geometry a = polygonal(OverlayNGRobust.overlay(grown, kept, OverlayNG.UNION));
        if (a.isEmpty() || !IsValidOp.isValid(a)) {
            Geometry nearer = g >= 0.5 ? union : block;
            return Optional.of(new MorphedFeature(relation, g, nearer.copy(), "fallback:invalid-intermediate"));
        }
        return Optional.of(new MorphedFeature(relation, g, a, status));
    }

    /** The polygons of an overlay result (an intersection of areas can carry lines and points where they touch). */
    static Geometry polygonal(Geometry g) {
        if (g.getDimension() == 2 && (g instanceof org.locationtech.jts.geom.Polygonal)) {
            return g;
        }
        return FACTORY.buildGeometry(PolygonExtracter.getPolygons(g));
    }

    @Override
    public Optional<String> fallback() {
        return status.startsWith("fallback:") ? Optional.of(status) : Optional.empty();
    }
}
