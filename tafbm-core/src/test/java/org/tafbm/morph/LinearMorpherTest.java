package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.metrics.TestPolygons;
import org.tafbm.metrics.TestPolygons.NlsPair;

class LinearMorpherTest {
    private static final LinearMorpher LINEAR = new LinearMorpher();

    static Geometry read(String wkt) {
        try {
            return new WKTReader().read(wkt);
        } catch (ParseException e) {
            throw new IllegalArgumentException(e);
        }
    }

    /** Normalized, exact comparison of the morph at g with the expected WKT; the result must be valid. */
    static void assertMorph(String a, String b, double g, String expected) {
        MorphResult r = LINEAR.plan(read(a), read(b)).evaluate(g);
        assertThat(r.isFallback()).as("status %s", r.status()).isFalse();
        assertThat(r.geometry().isValid()).isTrue();
        Geometry actual = r.geometry().norm();
        Geometry want = read(expected).norm();
        assertThat(actual.equalsExact(want, 1e-12)).as("%s, expected %s", actual, want).isTrue();
    }

    @Test
    void nameIsLinear() {
        assertThat(LINEAR.name()).isEqualTo("linear");
    }

    /** Same vertex structure: each corner moves straight to its counterpart, (0.5·2 + 0.5·4) = 3. */
    @Test
    void squareToBiggerSquare() {
        assertMorph("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))", "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))", 0.5,
                "POLYGON ((0 0, 3 0, 3 3, 0 3, 0 0))");
    }

    /**
     * Union resampling: b (perimeter 32) has an extra vertex (1 -2) at arc length 3, i.e. 3/32 of its
     * perimeter. On a (perimeter 16) that position is 1.5 along the bottom side, (1.5 0); the corners correspond
     * corner to corner (every other start pairing costs more), so at g = 0.5 the bottom side gets the vertex
     * ((1.5 + 1)/2, (0 − 2)/2) = (1.25 −1) and the corners are the midpoints (−1 −1), (5 −1), (5 5), (−1 5).
     * b is given clockwise and a starts at another corner, which must not matter.
     */
    @Test
    void unionOfArcLengthPositions() {
        assertMorph("POLYGON ((4 4, 0 4, 0 0, 4 0, 4 4))", "POLYGON ((-2 -2, -2 6, 6 6, 6 -2, 1 -2, -2 -2))", 0.5,
                "POLYGON ((-1 -1, 1.25 -1, 5 -1, 5 5, -1 5, -1 -1))");
    }

    /** b's vertices at positions a already has: the union adds nothing; a's midpoints move halfway. */
    @Test
    void subsetOfPositions() {
        assertMorph("POLYGON ((0 0, 2 0, 4 0, 4 2, 4 4, 2 4, 0 4, 0 2, 0 0))",
                "POLYGON ((-2 -2, 6 -2, 6 6, -2 6, -2 -2))", 0.25,
                // 0.25·a + 0.75·b: corners (−1.5 −1.5), (5.5 −1.5), …; midpoints (2 −1.5), (5.5 2), (2 5.5), (−1.5 2)
                "POLYGON ((-1.5 -1.5, 2 -1.5, 5.5 -1.5, 5.5 2, 5.5 5.5, 2 5.5, -1.5 5.5, -1.5 2, -1.5 -1.5))");
    }

    /** A hole only in a shrinks about its centroid (5 5) by g. */
    @Test
    void holeOnlyInDetailedShrinksToItsCentre() {
        assertMorph("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))",
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))", 0.5,
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4.5 4.5, 5.5 4.5, 5.5 5.5, 4.5 5.5, 4.5 4.5))");
    }

    /** A hole only in b grows from its centre, by 1 − g. */
    @Test
    void holeOnlyInGeneralizedGrowsFromItsCentre() {
        assertMorph("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))",
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))", 0.75,
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4.75 4.75, 5.25 4.75, 5.25 5.25, 4.75 5.25, 4.75 4.75))");
    }

    /** Overlapping holes pair up and interpolate like the shell. */
    @Test
    void overlappingHolesInterpolate() {
        assertMorph("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))",
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (3 3, 7 3, 7 7, 3 7, 3 3))", 0.5,
                "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (3.5 3.5, 6.5 3.5, 6.5 6.5, 3.5 6.5, 3.5 3.5))");
    }

    /**
     * a's hole near its right side shrinks about (8.5 5) while the shell shrinks to 0 … 8: at g = 0.5 the hole
     * (8.25 … 8.75) lies outside the shell, the straight-line morph is invalid, and the result is a, reported.
     */
    @Test
    void invalidIntermediateFallsBackToTheNearerEnd() {
        Geometry a = read("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (8 4, 9 4, 9 6, 8 6, 8 4))");
        Geometry b = read("POLYGON ((0 0, 6 0, 6 6, 0 6, 0 0))");
        MorphPlan plan = LINEAR.plan(a, b);
        MorphResult mid = plan.evaluate(0.5);
        assertThat(mid.isFallback()).isTrue();
        assertThat(mid.status()).isEqualTo("fallback:invalid-intermediate");
        assertThat(mid.geometry().equalsExact(a)).isTrue();
        MorphResult low = plan.evaluate(0.4);
        assertThat(low.status()).isEqualTo("fallback:invalid-intermediate");
        assertThat(low.geometry().equalsExact(b)).isTrue();
        // near a the hole is still inside
        assertThat(plan.evaluate(0.95).isFallback()).isFalse();
    }

    @Test
    void endsAreCopiesNotTheInputs() {
        Geometry a = read("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))");
        Geometry b = read("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))");
        MorphPlan plan = LINEAR.plan(a, b);
        Polygon at1 = plan.at(1);
        assertThat(at1).isNotSameAs(a);
        assertThat(at1.equalsExact(a)).isTrue();
        at1.getCoordinates()[0].x = 99; // mutating a result touches neither the plan nor the input
        assertThat(plan.at(1).equalsExact(a)).isTrue();
        assertThat(a.getCoordinates()[0].x).isEqualTo(0);
        assertThat(plan.fallback()).isEmpty();
    }

    @Test
    void badInputIsReported() {
        Geometry ok = read("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))");
        assertThatThrownBy(() -> LINEAR.plan(null, ok)).isInstanceOf(MorphInputException.class)
                .extracting(e -> ((MorphInputException) e).reason()).isEqualTo("null-detailed");
        assertThatThrownBy(() -> LINEAR.plan(ok, read("POLYGON ((0 0, 3 3, 3 0, 0 2, 0 0))")))
                .isInstanceOf(MorphInputException.class)
                .extracting(e -> ((MorphInputException) e).reason()).isEqualTo("invalid-generalized");
        assertThatThrownBy(() -> LINEAR.plan(read("POINT (1 1)"), ok)).isInstanceOf(MorphInputException.class)
                .extracting(e -> ((MorphInputException) e).reason()).isEqualTo("not-polygonal-detailed");
        MorphPlan plan = LINEAR.plan(ok, read("MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0)))"));
        assertThatThrownBy(() -> plan.evaluate(1.5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("[0, 1]");
        assertThatThrownBy(() -> plan.evaluate(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    /**
     * All 574 NLS pairs: g = 1 and g = 0 give a and b exactly (equalsExact, same vertex order); every result at
     * g = 0.05 … 0.95 is valid; the fallbacks are counted and printed, and each is the nearer end.
     */
    @Test
    void endsExactAndEveryResultValidOnAllNlsPairs() {
        List<NlsPair> pairs = TestPolygons.nlsPairs();
        assertThat(pairs).hasSize(574);
        int results = 0;
        int fallbacks = 0;
        List<String> fallbackPairs = new ArrayList<>();
        for (NlsPair p : pairs) {
            MorphPlan plan = LINEAR.plan(p.a(), p.b());
            MorphResult r1 = plan.evaluate(1);
            MorphResult r0 = plan.evaluate(0);
            assertThat(r1.isFallback() || r0.isFallback()).isFalse();
            assertThat(r1.geometry().equalsExact(p.a())).as("pair %s at g = 1", p.id()).isTrue();
            assertThat(r0.geometry().equalsExact(p.b())).as("pair %s at g = 0", p.id()).isTrue();
            boolean any = false;
            for (int k = 1; k <= 19; k++) {
                double g = k * 0.05;
                MorphResult r = plan.evaluate(g);
                results++;
                assertThat(r.geometry().isValid()).as("pair %s at g = %s", p.id(), g).isTrue();
                if (r.isFallback()) {
                    fallbacks++;
                    any = true;
                    assertThat(r.reason()).isEqualTo("invalid-intermediate");
                    assertThat(r.geometry().equalsExact(g >= 0.5 ? p.a() : p.b())).isTrue();
                }
            }
            if (any) {
                fallbackPairs.add(p.id());
            }
        }
        System.out.printf("LinearMorpher on %d NLS pairs, g = 0.05 … 0.95: %d results, %d invalid straight-line "
                + "intermediates replaced by the nearer end (%.2f%%), in %d pairs: %s%n", pairs.size(), results,
                fallbacks, 100.0 * fallbacks / results, fallbackPairs.size(), fallbackPairs);
        // a baseline that fell back everywhere would measure nothing
        assertThat(fallbacks).isLessThan(results / 10);
    }

    /** Start vertex and orientation of either input do not change the morph (normalized), on all NLS pairs. */
    @Test
    void independentOfStartVertexAndOrientationOnAllNlsPairs() {
        int compared = 0;
        for (NlsPair p : TestPolygons.nlsPairs()) {
            Polygon a2 = TestPolygons.reversed(TestPolygons.startAt(p.a(), 2));
            Polygon b2 = TestPolygons.startAt(TestPolygons.reversed(p.b()), 1);
            MorphPlan plan = LINEAR.plan(p.a(), p.b());
            MorphPlan plan2 = LINEAR.plan(a2, b2);
            for (double g : new double[] {0.3, 0.7}) {
                MorphResult r = plan.evaluate(g);
                MorphResult r2 = plan2.evaluate(g);
                assertThat(r2.status()).as("pair %s", p.id()).isEqualTo(r.status());
                if (!r.isFallback()) {
                    assertThat(r2.geometry().norm().equalsExact(r.geometry().norm(), 1e-6))
                            .as("pair %s at g = %s: %s vs %s", p.id(), g, r.geometry(), r2.geometry()).isTrue();
                    compared++;
                }
            }
        }
        assertThat(compared).isGreaterThan(1000);
    }
}
