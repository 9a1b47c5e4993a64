package org.tafbm.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.tafbm.metrics.TestPolygons.reversed;
import static org.tafbm.metrics.TestPolygons.startAt;
import static org.tafbm.metrics.TestPolygons.transform;
import static org.tafbm.metrics.TestPolygons.wkt;

import java.util.List;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.tafbm.metrics.TestPolygons.NlsPair;

class TurningFunctionDistanceTest {
    static final Polygon SQUARE = wkt("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))");
    static final Polygon L_SHAPE = wkt("POLYGON ((0 0, 3 0, 3 1, 1 1, 1 2.5, 0 2.5, 0 0))");

    /**
     * Square against a 2:1 rectangle, derived by hand.
     *
     * <p>Perimeters normalized to 1. The square's turning function Θ_S is 0, π/2, π, 3π/2 on the quarters
     * [0, 1/4), [1/4, 1/2), [1/2, 3/4), [3/4, 1). The rectangle 2 × 1 (perimeter 6) starting at a long side has
     * Θ_R = 0 on [0, 1/3), π/2 on [1/3, 1/2), π on [1/2, 5/6), 3π/2 on [5/6, 1).
     *
     * <p>Event t = 0 (vertex 0 of each aligned): f = Θ_R − Θ_S is 0 on [0, 1/4), −π/2 on [1/4, 1/3), 0 on
     * [1/3, 3/4), −π/2 on [3/4, 5/6), 0 on [5/6, 1). So f = −π/2 on a set of measure 1/6 and 0 elsewhere:
     * mean μ = −π/12, ∫f² = (π²/4)(1/6) = π²/24, and with the optimal rotation θ* = −μ
     * D² = ∫f² − μ² = π²/24 − π²/144 = 5π²/144, D = π√5/12 ≈ 0.58542.
     *
     * <p>Every other event gives the same: aligning the rectangle's short side with a square side instead gives
     * f = +π/2 on [1/6, 1/4) and [2/3, 3/4), again measure 1/6; the square's 4-fold and the rectangle's 2-fold
     * symmetry cover the rest. D² is concave between events, so this is the minimum. (Check off an event:
     * shifting the rectangle by 1/24 gives f = ±π/2 on four pieces of 1/24 with mean 0, D² = π²/24 > 5π²/144.)
     */
    @Test
    void squareAgainstTwoByOneRectangleIsPiRootFiveOverTwelve() {
        Polygon rect = wkt("POLYGON ((0 0, 2 0, 2 1, 0 1, 0 0))");
        assertThat(TurningFunctionDistance.distance(SQUARE, rect)).isCloseTo(Math.PI * Math.sqrt(5) / 12, within(1e-12));
    }

    /**
     * The same derivation for an r:1 rectangle: its long side takes p = r/(2(r + 1)) of the perimeter, f = ∓π/2 on
     * a set of measure w = 2p − 1/2 = (r − 1)/(2(r + 1)), so D² = (π²/4)(w − w²), D = (π/2)√(w(1 − w)); this tends to
     * π/4 for a needle (w → 1/2).
     */
    @ParameterizedTest
    @CsvSource({"1", "2", "3", "10", "1000"})
    void squareAgainstRectangles(double r) {
        Polygon rect = wkt("POLYGON ((0 0, " + r + " 0, " + r + " 1, 0 1, 0 0))");
        double w = (r - 1) / (2 * (r + 1));
        double expected = Math.PI / 2 * Math.sqrt(w * (1 - w));
        assertThat(TurningFunctionDistance.distance(SQUARE, rect)).isCloseTo(expected, within(1e-12));
        assertThat(TurningFunctionDistance.distance(rect, SQUARE)).isCloseTo(expected, within(1e-12));
    }

    @Test
    void optimalRotationIsTheAngleBetweenRotatedCopies() {
        double angle = Math.toRadians(30);
        Polygon rotated = transform(L_SHAPE, AffineTransformation.rotationInstance(angle, 0.3, 0.7));
        TurningFunctionDistance.Match m = TurningFunctionDistance.match(L_SHAPE, rotated);
        assertThat(m.distance()).isLessThan(1e-9);
        assertThat(m.rotation()).isCloseTo(angle, within(1e-9));
        assertThat(m.shift()).isCloseTo(0.0, within(1e-12));
        // start the copy 2 vertices later: the shift is the arc length of the first two sides, (3 + 1)/11
        TurningFunctionDistance.Match m2 = TurningFunctionDistance.match(L_SHAPE, startAt(rotated, 2));
        assertThat(m2.distance()).isLessThan(1e-9);
        assertThat(m2.shift()).isCloseTo(4.0 / 11.0, within(1e-12));
        assertThat(m2.rotation()).isCloseTo(angle, within(1e-9));
    }

    @Test
    void holesAreIgnored() {
        Polygon withHole = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 3, 3 3, 3 2, 2 2))");
        assertThat(TurningFunctionDistance.distance(withHole, SQUARE)).isLessThan(1e-9);
    }

    @Test
    void repeatedAndCollinearVerticesDoNotMatter() {
        Polygon noisy = wkt("POLYGON ((0 0, 0.5 0, 0.5 0, 1 0, 1 0.25, 1 1, 0 1, 0 1, 0 0))");
        assertThat(TurningFunctionDistance.distance(noisy, SQUARE)).isLessThan(1e-12);
    }

    @Test
    void badInputIsRejectedWithAMessage() {
        assertThatThrownBy(() -> TurningFunctionDistance.distance(wkt("POLYGON EMPTY"), SQUARE))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("empty");
        assertThatThrownBy(() -> TurningFunctionDistance.distance(SQUARE, null))
                .isInstanceOf(NullPointerException.class);
        // a figure eight turns 0 in all
        Polygon bowtie = wkt("POLYGON ((0 0, 3 3, 3 0, 0 2, 0 0))");
        assertThatThrownBy(() -> TurningFunctionDistance.distance(bowtie, SQUARE))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("not simple");
        Polygon flat = wkt("POLYGON ((0 0, 1 0, 2 0, 0 0))");
        assertThatThrownBy(() -> TurningFunctionDistance.distance(flat, SQUARE))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("fewer than 3");
    }

    /**
     * Every detailed NLS footprint (moved next to the origin first, where coordinates carry 1e-14 m of rounding
     * instead of 1e-9 m) against its own translated, rotated, scaled, restarted and reversed copies: 0 within 1e-9.
     */
    @Test
    void zeroUnderSimilarityTransformsOnAllNlsFootprints() {
        double worst = 0;
        for (NlsPair p : TestPolygons.nlsPairs()) {
            Polygon a = TestPolygons.toOrigin(p.a());
            TurningFunctionDistance tfd = TurningFunctionDistance.of(a);
            int n = a.getExteriorRing().getNumPoints() - 1;
            List<Polygon> copies = List.of(
                    transform(a, AffineTransformation.translationInstance(123.456, -78.9)),
                    transform(a, AffineTransformation.rotationInstance(0.7, 5, 5)),
                    transform(a, AffineTransformation.scaleInstance(3.7, 3.7)),
                    transform(a, AffineTransformation.scaleInstance(0.013, 0.013)),
                    startAt(a, n / 2),
                    reversed(a),
                    reversed(startAt(transform(a, AffineTransformation.rotationInstance(-2.1)), 1)));
            for (Polygon c : copies) {
                double d = tfd.distance(c);
                worst = Math.max(worst, d);
                assertThat(d).as("pair %s", p.id()).isLessThan(1e-9);
            }
        }
        System.out.printf("TFD of NLS footprints against similar copies: largest %.3g rad%n", worst);
    }

    @Test
    void startVertexAndOrientationDoNotMatterOnRealCoordinates() {
        for (NlsPair p : TestPolygons.nlsPairs().subList(0, 100)) {
            double d = TurningFunctionDistance.distance(p.a(), p.b());
            int n = p.b().getExteriorRing().getNumPoints() - 1;
            assertThat(TurningFunctionDistance.distance(startAt(p.a(), 1), reversed(startAt(p.b(), n - 1))))
                    .as("pair %s", p.id()).isCloseTo(d, within(1e-9));
        }
    }

    /**
     * The exact value against a brute-force reference on the real NLS pairs (a against b). The reference samples
     * the shift densely instead of visiting the events: for each of N = 4096 shifts t = k/N it integrates
     * (Θ_A(s + t) − Θ_B(s) − mean)² exactly over the common refinement of the two step functions, and keeps the
     * least. It is an independent implementation (its own arc-length walk and merge, no code shared with the
     * class).
     *
     * <p>What must hold: (1) the exact minimum is never above the reference (the reference sees only some shifts;
     * if the exact value were above it, a minimum between events would have been missed, i.e. the concavity
     * argument or the code were wrong), up to 1e-12 of rounding in D²; (2) the reference is above the exact value
     * by at most L/(2N) in D², where L bounds |dD²/dt|: as t moves, only A's breakpoints move, each with its jump
     * J_i, and dD²/dt = Σ J_i·(f₊ + f₋ − 2·mean), so L = 2·Σ|J_i|·(R_A + R_B) with R the range of each turning
     * function's values plus 2π (a window of length 1 of the shifted function mixes Θ and Θ + 2π). The measured deviations are printed.
     */
    @Test
    void agreesWithDenseShiftSamplingOnNlsPairs() {
        int n = 4096;
        double worst = 0;
        double worstRel = 0;
        for (NlsPair p : TestPolygons.nlsPairs()) {
            double exact = TurningFunctionDistance.distance(p.a(), p.b());
            Step a = Step.of(p.a());
            Step b = Step.of(p.b());
            double ref2 = Double.POSITIVE_INFINITY;
            for (int k = 0; k < n; k++) {
                ref2 = Math.min(ref2, variance(a, b, (double) k / n));
            }
            double exact2 = exact * exact;
            double bound = 2 * a.totalJump() * (a.range() + b.range()) / (2.0 * n);
            assertThat(exact2).as("pair %s: exact D² above a sampled shift's", p.id()).isLessThanOrEqualTo(ref2 + 1e-12);
            assertThat(ref2 - exact2).as("pair %s", p.id()).isLessThanOrEqualTo(bound);
            worst = Math.max(worst, Math.sqrt(ref2) - exact);
            worstRel = Math.max(worstRel, (ref2 - exact2) / bound);
        }
        System.out.printf("TFD exact vs %d-shift reference on %d NLS pairs: reference at most %.2e rad above, "
                + "at most %.1f%% of the bound L/(2N)%n", n, TestPolygons.nlsPairs().size(), worst, 100 * worstRel);
    }

    @Property(tries = 200)
    void exactIsNeverAboveAnySampledShift(@ForAll("polygons") Polygon a, @ForAll("polygons") Polygon b,
            @ForAll @DoubleRange(min = 0, max = 1, maxIncluded = false) double t) {
        double exact = TurningFunctionDistance.distance(a, b);
        assertThat(exact * exact).isLessThanOrEqualTo(variance(Step.of(a), Step.of(b), t) + 1e-12);
    }

    /** A turning function as a step function on [0, 1): breakpoints x (x[0] = 0) and values v, CCW. */
    record Step(double[] x, double[] v) {
        static Step of(Polygon p) {
            Coordinate[] c = p.getExteriorRing().getCoordinates();
            if (!org.locationtech.jts.algorithm.Orientation.isCCW(c)) {
                c = p.getExteriorRing().reverse().getCoordinates();
            }
            int m = c.length - 1;
            double[] len = new double[m];
            double[] v = new double[m];
            double per = 0;
            for (int i = 0; i < m; i++) {
                double dx = c[i + 1].x - c[i].x;
                double dy = c[i + 1].y - c[i].y;
                len[i] = Math.hypot(dx, dy);
                per += len[i];
                double dir = Math.atan2(dy, dx);
                if (i == 0) {
                    v[i] = dir;
                } else {
                    double turn = dir - v[i - 1];
                    turn -= 2 * Math.PI * Math.round(turn / (2 * Math.PI));
                    v[i] = v[i - 1] + turn;
                }
            }
            double[] x = new double[m];
            double cum = 0;
            for (int i = 0; i < m; i++) {
                x[i] = cum / per;
                cum += len[i];
            }
            return new Step(x, v);
        }

        /** Θ(u) for any real u, with Θ(u + 1) = Θ(u) + 2π. */
        double at(double u) {
            double fl = Math.floor(u);
            double r = u - fl;
            int i = java.util.Arrays.binarySearch(x, r);
            if (i < 0) {
                i = -i - 2;
            }
            return v[Math.max(0, i)] + 2 * Math.PI * fl;
        }

        double totalJump() {
            double sum = 0;
            for (int i = 1; i < v.length; i++) {
                sum += Math.abs(v[i] - v[i - 1]);
            }
            return sum + Math.abs(v[0] + 2 * Math.PI - v[v.length - 1]);
        }

        double range() {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (double d : v) {
                lo = Math.min(lo, d);
                hi = Math.max(hi, d);
            }
            return hi - lo + 2 * Math.PI; // a window of length 1 of the shifted function mixes v and v + 2π
        }
    }

    /** ∫₀¹ (Θ_A(s + t) − Θ_B(s) − mean)² ds, exactly, by merging the breakpoints. */
    static double variance(Step a, Step b, double t) {
        java.util.TreeSet<Double> cuts = new java.util.TreeSet<>();
        cuts.add(0.0);
        cuts.add(1.0);
        for (double xa : a.x()) {
            double s = xa - t;
            cuts.add(s < 0 ? s + 1 : s);
        }
        for (double xb : b.x()) {
            cuts.add(xb);
        }
        Double[] c = cuts.toArray(new Double[0]);
        double s1 = 0;
        double s2 = 0;
        for (int i = 0; i + 1 < c.length; i++) {
            double w = c[i + 1] - c[i];
            double mid = (c[i] + c[i + 1]) / 2;
            double f = a.at(mid + t) - b.at(mid);
            s1 += w * f;
            s2 += w * f * f;
        }
        // the variance in the plain one-pass form: rounding is far below the tolerances used here
        return s2 - s1 * s1;
    }

    // ---- properties on random simple polygons ----

    @Provide
    Arbitrary<Polygon> polygons() {
        return TestPolygons.starPolygons();
    }

    @Property(tries = 300)
    void symmetric(@ForAll("polygons") Polygon a, @ForAll("polygons") Polygon b) {
        assertThat(TurningFunctionDistance.distance(a, b))
                .isCloseTo(TurningFunctionDistance.distance(b, a), within(1e-9));
    }

    @Property(tries = 300)
    void triangleInequality(@ForAll("polygons") Polygon a, @ForAll("polygons") Polygon b,
            @ForAll("polygons") Polygon c) {
        double ab = TurningFunctionDistance.distance(a, b);
        double bc = TurningFunctionDistance.distance(b, c);
        double ac = TurningFunctionDistance.distance(a, c);
        assertThat(ac).isLessThanOrEqualTo(ab + bc + 1e-9);
    }

    /**
     * Similar copies: rotated, scaled, translated, restarted and reversed. The copy is computed in doubles, so it
     * is similar only up to rounding, and TFD grows like the square root of a breakpoint's displacement: a
     * translation by 10^k sizes of the polygon displaces breakpoints by about 10^(k − 16) of the perimeter. The
     * translation is therefore up to 1000 sizes (10^-13, below the class's snap of 1e-12), where 0 within 1e-9
     * is a fair demand; a 0.006-wide polygon moved 256 away is a different polygon at 1e-11 and measures 2e-6.
     */
    @Property(tries = 300)
    void zeroForSimilarCopies(@ForAll("polygons") Polygon a, @ForAll @DoubleRange(min = -10, max = 10) double angle,
            @ForAll @DoubleRange(min = 0.01, max = 100) double scale,
            @ForAll @DoubleRange(min = -1000, max = 1000) double sizes) {
        double dx = sizes * scale;
        AffineTransformation t = AffineTransformation.rotationInstance(angle).scale(scale, scale).translate(dx, -dx / 3);
        Polygon copy = reversed(startAt(transform(a, t), 3));
        assertThat(TurningFunctionDistance.distance(a, copy)).isLessThan(1e-9);
    }
}
