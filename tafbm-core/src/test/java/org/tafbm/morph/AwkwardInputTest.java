package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.scale.ScaleMapping;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/**
 * The catalogue of awkward input through the Java API (docs/awkward-input.md lists the same cases and outcomes).
 * Each case either plans and gives a valid polygon at every g tried, or fails with a MorphInputException whose
 * reason names the problem and the side.
 */
class AwkwardInputTest {
    private static final String SQUARE = "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))";
    private static final TafbmMorpher MORPHER = new TafbmMorpher();

    static Stream<Arguments> rejected() {
        return Stream.of(
                Arguments.of("null", null, SQUARE, "null-detailed"),
                Arguments.of("empty", "POLYGON EMPTY", SQUARE, "empty-detailed"),
                Arguments.of("Point", "POINT (5 5)", SQUARE, "not-polygonal-detailed"),
                Arguments.of("LineString", SQUARE, "LINESTRING (0 0, 10 10)", "not-polygonal-generalized"),
                Arguments.of("MultiPolygon of two parts", "MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0)), ((6 6, 9 6, 9 9,"
                        + " 6 9, 6 6)))", SQUARE, "multipart-detailed"),
                Arguments.of("bow-tie", "POLYGON ((0 0, 10 10, 10 0, 0 10, 0 0))", SQUARE, "invalid-detailed"),
                Arguments.of("self-touching ring", "POLYGON ((0 0, 10 0, 10 10, 5 0, 0 10, 0 0))", SQUARE,
                        "invalid-detailed"),
                Arguments.of("spike", "POLYGON ((0 0, 10 0, 10 10, 10 15, 10 10, 0 10, 0 0))", SQUARE,
                        "invalid-detailed"),
                Arguments.of("zero area", SQUARE, "POLYGON ((0 0, 10 0, 20 0, 0 0))", "invalid-generalized"),
                Arguments.of("hole outside the shell", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0),"
                        + " (12 2, 14 2, 14 4, 12 4, 12 2))", SQUARE, "invalid-detailed"),
                Arguments.of("hole crossing the shell", SQUARE, "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0),"
                        + " (8 2, 12 2, 12 4, 8 4, 8 2))", "invalid-generalized"),
                Arguments.of("nested holes", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 9 1, 9 9, 1 9, 1 1),"
                        + " (3 3, 5 3, 5 5, 3 5, 3 3))", SQUARE, "invalid-detailed"),
                Arguments.of("overlapping holes", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 5 1, 5 5, 1 5, 1 1),"
                        + " (3 3, 7 3, 7 7, 3 7, 3 3))", SQUARE, "invalid-detailed"),
                Arguments.of("bow-tie hole", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 6 6, 6 2, 2 6, 2 2))",
                        SQUARE, "invalid-detailed"),
                Arguments.of("holes cutting the interior", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0),"
                        + " (5 0, 6 5, 4 5, 5 0), (5 10, 4 5, 6 5, 5 10))", SQUARE, "invalid-detailed"),
                Arguments.of("NaN coordinate", "POLYGON ((0 0, 10 0, NaN 10, 0 10, 0 0))", SQUARE,
                        "non-finite-detailed"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("rejected")
    void rejectedWithAReason(String name, String wktA, String wktB, String reason) {
        Geometry a = wktA == null ? null : Shapes.wkt(wktA);
        Geometry b = wktB == null ? null : Shapes.wkt(wktB);
        assertThatThrownBy(() -> MORPHER.plan(a, b)).isInstanceOfSatisfying(MorphInputException.class, e -> {
            assertThat(e.reason()).isEqualTo(reason);
            assertThat(e.getMessage()).contains(reason.substring(reason.lastIndexOf('-') + 1));
        });
    }

    /**
     * Polygons with holes are accepted by a fast test that is stricter than IsValidOp (rings may not touch) and
     * asked of IsValidOp where it fails: the verdict must be IsValidOp's on seeded random holes (rectangles and
     * triangles on a grid in and around a square shell: touching, crossing, nested, overlapping and clean cases).
     */
    @Test
    void polygonsWithHolesAreCheckedAsIsValidOpDoes() {
        java.util.Random rnd = new java.util.Random(13);
        org.locationtech.jts.geom.GeometryFactory f = NlsPairs.FACTORY;
        int accepted = 0;
        int rejected = 0;
        for (int k = 0; k < 4000; k++) {
            org.locationtech.jts.geom.LinearRing[] holes = new org.locationtech.jts.geom.LinearRing[1 + rnd.nextInt(3)];
            for (int h = 0; h < holes.length; h++) {
                holes[h] = f.createLinearRing(rnd.nextBoolean() ? rectangle(rnd) : triangle(rnd));
            }
            Polygon p = f.createPolygon(f.createLinearRing(Shapes.wkt(SQUARE).getCoordinates()), holes);
            boolean jts = IsValidOp.isValid(p) && p.getArea() > 0;
            boolean ours;
            try {
                MorphInput.polygon(p, "detailed");
                ours = true;
            } catch (MorphInputException e) {
                assertThat(e.reason()).isEqualTo("invalid-detailed");
                ours = false;
            }
            assertThat(ours).as(p.toText()).isEqualTo(jts);
            if (ours) {
                accepted++;
            } else {
                rejected++;
            }
        }
        assertThat(accepted).isGreaterThan(400);
        assertThat(rejected).isGreaterThan(400);
    }

    private static Coordinate[] rectangle(java.util.Random rnd) {
        int x0 = rnd.nextInt(11);
        int y0 = rnd.nextInt(11);
        int x1 = Math.min(12, x0 + 1 + rnd.nextInt(4));
        int y1 = Math.min(12, y0 + 1 + rnd.nextInt(4));
        return new Coordinate[] {new Coordinate(x0, y0), new Coordinate(x1, y0), new Coordinate(x1, y1),
            new Coordinate(x0, y1), new Coordinate(x0, y0)};
    }

    private static Coordinate[] triangle(java.util.Random rnd) {
        Coordinate a = new Coordinate(rnd.nextInt(11), rnd.nextInt(11));
        Coordinate b = new Coordinate(rnd.nextInt(11), rnd.nextInt(11));
        Coordinate c = new Coordinate(rnd.nextInt(11), rnd.nextInt(11));
        return new Coordinate[] {a, b, c, a.copy()};
    }

    @Test
    void infiniteCoordinate() {
        Polygon a = NlsPairs.FACTORY.createPolygon(new Coordinate[] {new Coordinate(0, 0), new Coordinate(10, 0),
            new Coordinate(Double.POSITIVE_INFINITY, 10), new Coordinate(0, 10), new Coordinate(0, 0)});
        assertThatThrownBy(() -> MORPHER.plan(a, Shapes.wkt(SQUARE))).isInstanceOfSatisfying(
                MorphInputException.class, e -> assertThat(e.reason()).isEqualTo("non-finite-detailed"));
    }

    /** Issue 14's far-out squares: an ordinary square far out morphs exactly; a span that overflows is a reason. */
    @Test
    void farOutCoordinatesMorphAndOverflowingSpansAreAReason() {
        double x0 = 1e150;
        Polygon far = NlsPairs.FACTORY.createPolygon(new Coordinate[] {new Coordinate(x0, x0),
            new Coordinate(x0 + 1e136, x0), new Coordinate(x0 + 1e136, x0 + 1e136), new Coordinate(x0, x0 + 1e136),
            new Coordinate(x0, x0)});
        MorphPlan plan = MORPHER.plan(far, far);
        assertThat(plan.at(0.5).isValid()).isTrue();
        assertThat(plan.at(1).equalsExact(far)).isTrue();
        // a 10 m L-shape a million kilometres out, against its 12 m square
        Polygon l = (Polygon) Shapes.wkt("POLYGON ((1e12 1e12, 1000000000010 1e12, 1000000000010 1000000000005, "
                + "1000000000005 1000000000005, 1000000000005 1000000000010, 1e12 1000000000010, 1e12 1e12))");
        Polygon sq = (Polygon) Shapes.wkt("POLYGON ((1e12 1e12, 1000000000012 1e12, 1000000000012 1000000000012, "
                + "1e12 1000000000012, 1e12 1e12))");
        MorphPlan out = MORPHER.plan(l, sq);
        assertThat(out.at(1).equalsExact(l)).isTrue();
        assertThat(out.evaluate(0.5).isFallback()).isFalse();
        assertThat(out.at(0.5).isValid()).isTrue();
        Polygon huge = NlsPairs.FACTORY.createPolygon(new Coordinate[] {new Coordinate(-1e300, -1e300),
            new Coordinate(1e300, -1e300), new Coordinate(1e300, 1e300), new Coordinate(-1e300, 1e300),
            new Coordinate(-1e300, -1e300)});
        assertThatThrownBy(() -> MORPHER.plan(huge, Shapes.wkt(SQUARE))).isInstanceOfSatisfying(
                MorphInputException.class, e -> assertThat(e.reason()).isEqualTo("too-large-detailed"));
        Polygon tiny = NlsPairs.FACTORY.createPolygon(new Coordinate[] {new Coordinate(0, 0),
            new Coordinate(1e-200, 0), new Coordinate(1e-200, 1e-200), new Coordinate(0, 1e-200),
            new Coordinate(0, 0)});
        assertThatThrownBy(() -> MORPHER.plan(Shapes.wkt(SQUARE), tiny)).isInstanceOfSatisfying(
                MorphInputException.class, e -> assertThat(e.reason()).isEqualTo("too-small-generalized"));
    }

    static Stream<Arguments> accepted() {
        return Stream.of(
                Arguments.of("MultiPolygon of one part", "MULTIPOLYGON (((0 0, 10 0, 10 4, 12 4, 12 6, 10 6, 10 10,"
                        + " 0 10, 0 0)))", SQUARE),
                Arguments.of("sliver", "POLYGON ((0 0, 100 0, 100 0.05, 0 0.05, 0 0))",
                        "POLYGON ((0 0, 100 0, 100 0.2, 0 0.2, 0 0))"),
                Arguments.of("repeated points", "POLYGON ((0 0, 0 0, 10 0, 10 4, 10 4, 12 4, 12 6, 10 6, 10 10, 0 10,"
                        + " 0 0))", SQUARE),
                Arguments.of("collinear vertices", "POLYGON ((0 0, 5 0, 10 0, 10 5, 10 10, 0 10, 0 0))", SQUARE),
                Arguments.of("b with more vertices than a", SQUARE,
                        "POLYGON ((0 0, 4 0, 4 -1, 6 -1, 6 0, 10 0, 10 10, 6 10, 6 11, 4 11, 4 10, 0 10, 0 0))"),
                Arguments.of("a and b far apart", SQUARE, "POLYGON ((1000 1000, 1012 1000, 1012 1011, 1000 1011,"
                        + " 1000 1000))"),
                Arguments.of("a equal to b", SQUARE, SQUARE),
                Arguments.of("b rotated 30°", "POLYGON ((0 0, 20 0, 20 6, 14 6, 14 10, 0 10, 0 0))",
                        "POLYGON ((0 0, 17.32 10, 12.32 18.66, -5 8.66, 0 0))"),
                Arguments.of("huge coordinates", "POLYGON ((1e9 1e9, 1000000010 1e9, 1000000010 1000000004, "
                        + "1000000012 1000000004, 1000000012 1000000006, 1000000010 1000000006, 1000000010 "
                        + "1000000010, 1e9 1000000010, 1e9 1e9))", "POLYGON ((1e9 1e9, 1000000011 1e9, 1000000011 "
                        + "1000000010, 1e9 1000000010, 1e9 1e9))"),
                Arguments.of("courtyard in a only", "POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0), (10 10, 20 10, 20 20,"
                        + " 10 20, 10 10))", "POLYGON ((-1 -1, 31 -1, 31 31, -1 31, -1 -1))"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("accepted")
    void acceptedAndValidAtEveryG(String name, String wktA, String wktB) {
        Geometry a = Shapes.wkt(wktA);
        Geometry b = Shapes.wkt(wktB);
        MorphPlan plan = MORPHER.plan(a, b);
        for (int k = 0; k <= 50; k++) {
            MorphResult r = plan.evaluate(k / 50.0);
            assertThat(IsValidOp.isValid(r.geometry())).as(name + " at g=" + k / 50.0 + ": " + r).isTrue();
            assertThat(r.isFallback()).as(name + " at g=" + k / 50.0 + ": " + r).isFalse();
        }
        assertThat(Shapes.sameShape(plan.at(0), (Polygon) b, 0)).isTrue();
        Polygon pa = a instanceof Polygon p ? p : (Polygon) a.getGeometryN(0);
        if (Shapes.isRectilinear(pa, 1) && Shapes.isRectilinear((Polygon) b, 1)) {
            double ends = Math.max(Shapes.maxCornerDeviation(pa, 0), Shapes.maxCornerDeviation((Polygon) b, 0));
            assertThat(Shapes.maxCornerDeviation(plan.at(0.5), 0)).as(name).isLessThanOrEqualTo(ends + 1e-6);
        }
    }

    @Test
    void gOutsideTheRangeAndBadScales() {
        MorphPlan plan = MORPHER.plan(Shapes.wkt(SQUARE), Shapes.wkt(SQUARE));
        for (double g : new double[] {Double.NaN, -0.1, 1.1, Double.POSITIVE_INFINITY}) {
            assertThatThrownBy(() -> plan.evaluate(g)).isInstanceOf(IllegalArgumentException.class)
                    .hasMessageContaining("g must be in [0, 1]");
        }
        assertThatThrownBy(() -> ScaleMapping.linear(50_000, 10_000)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("T_a");
    }

    /** A comb of 10,000 vertices against its bounding rectangle: plans and evaluates in bounded time. */
    @Test
    @Timeout(20)
    void tenThousandVertices() {
        List<Coordinate> c = new ArrayList<>();
        int teeth = 2_499;
        for (int i = 0; i < teeth; i++) {
            c.add(new Coordinate(2 * i, 0));
            c.add(new Coordinate(2 * i, 5));
            c.add(new Coordinate(2 * i + 1, 5));
            c.add(new Coordinate(2 * i + 1, 0));
        }
        c.add(new Coordinate(2 * teeth, 0));
        c.add(new Coordinate(2 * teeth, -10));
        c.add(new Coordinate(0, -10));
        c.add(new Coordinate(0, 0));
        Polygon a = NlsPairs.FACTORY.createPolygon(c.toArray(new Coordinate[0]));
        assertThat(a.getNumPoints()).isGreaterThanOrEqualTo(10_000);
        Polygon b = (Polygon) a.getEnvelope();
        MorphPlan plan = MORPHER.plan(a, b);
        for (double g : new double[] {0.1, 0.5, 0.9}) {
            assertThat(IsValidOp.isValid(plan.at(g))).isTrue();
        }
        Polygon moved = (Polygon) AffineTransformation.translationInstance(3, 3).transform(a);
        assertThat(IsValidOp.isValid(MORPHER.plan(a, moved).at(0.5))).isTrue();
    }
}
