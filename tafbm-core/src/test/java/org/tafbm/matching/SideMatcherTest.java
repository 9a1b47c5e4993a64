package org.tafbm.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.tafbm.internal.Rings;
import org.tafbm.testdata.Shapes;

/** Side matching (section 3.3, eq. 5-8): rings in, the subsets, split points and classification out. */
class SideMatcherTest {
    private static Coordinate[] ring(String wkt) {
        return Rings.cleanCcw(Shapes.polygon(wkt).getExteriorRing());
    }

    private static int[] splits(SideMatching m) {
        int[] s = new int[m.sizeB() + 1];
        for (int j = 0; j <= m.sizeB(); j++) {
            s[j] = m.split(j);
        }
        return s;
    }

    private static boolean[] homogeneous(SideMatching m) {
        boolean[] h = new boolean[m.sizeA()];
        for (int i = 0; i < h.length; i++) {
            h[i] = m.isHomogeneous(i);
        }
        return h;
    }

    /**
     * Figure 6: a's five bottom sides a1 … a5 form the subset of b's bottom side; a1 and a5 are homogeneous, the
     * bump a2, a3, a4 heterogeneous (eq. 7, 8 with δ = 20°); each other side of a is its own subset.
     */
    @Test
    void paperFigure6() {
        Coordinate[] a = Rings.cleanCcw(Shapes.paperFigure6().getExteriorRing());
        Coordinate[] b = ring("POLYGON ((0 0, 136 0, 136 80, 0 80, 0 0))");
        SideMatching m = SideMatcher.match(a, b, 10, 20);
        assertThat(m.sizeA()).isEqualTo(8);
        assertThat(m.sizeB()).isEqualTo(4);
        assertThat(m.vertexA(0)).isEqualTo(new Coordinate(0, 0));
        assertThat(m.vertexB(0)).isEqualTo(new Coordinate(0, 0));
        assertThat(splits(m)).containsExactly(0, 5, 6, 7, 8);
        int[] subsets = new int[8];
        for (int i = 0; i < 8; i++) {
            subsets[i] = m.subsetOf(i);
            assertThat(m.isInserted(i)).isFalse();
        }
        assertThat(subsets).containsExactly(0, 0, 0, 0, 0, 1, 2, 3);
        assertThat(homogeneous(m)).containsExactly(true, false, false, false, true, true, true, true);
        assertThat(m.vertexA(1).distance(m.vertexA(0))).isCloseTo(41, within(1e-12));
        assertThat(m.vertexA(5).distance(m.vertexA(4))).isCloseTo(59, within(1e-12));
    }

    /** A b vertex with no a vertex within r takes the nearest boundary point, cutting a's side in two pieces. */
    @Test
    void aVertexBeyondTheRadiusSplitsTheSide() {
        Coordinate[] a = ring("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Coordinate[] b = ring("POLYGON ((0 0, 4 -0.5, 10 0, 10 10, 0 10, 0 0))");
        SideMatching m = SideMatcher.match(a, b, 1, 20);
        assertThat(m.sizeA()).isEqualTo(5);
        assertThat(m.vertexA(1)).isEqualTo(new Coordinate(4, 0));
        assertThat(m.isInserted(1)).isTrue();
        assertThat(m.sourceSideA(0)).isEqualTo(m.sourceSideA(1));
        assertThat(splits(m)).containsExactly(0, 1, 2, 3, 4, 5);
        // the pieces keep the bottom side's direction; b's sides (4, −0.5) → (0, 0) etc. turn by 7.1°: within δ
        assertThat(homogeneous(m)).containsOnly(true);
    }

    /**
     * The order repair: two b vertices whose nearest a vertex is the same corner. Only the closer one keeps it;
     * the other is placed again on a's boundary between its neighbours' split points, where it cuts a's left
     * side, so the subsets stay a cyclically ordered partition.
     */
    @Test
    void twoBVerticesOnOneCornerKeepTheirOrder() {
        Coordinate[] a = ring("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Coordinate[] b = ring("POLYGON ((0 0, 10 0, 10 10, 0.4 10, 0 9.5, 0 0))");
        SideMatching m = SideMatcher.match(a, b, 2, 20);
        assertThat(m.sizeB()).isEqualTo(5);
        assertThat(m.sizeA()).isEqualTo(5);
        assertThat(m.vertexB(3)).isEqualTo(new Coordinate(0.4, 10));
        assertThat(m.vertexA(m.split(3))).isEqualTo(new Coordinate(0, 10)); // the closer b vertex keeps the corner
        assertThat(m.vertexA(m.split(4))).isEqualTo(new Coordinate(0, 9.5)); // the other cuts the left side
        assertThat(m.isInserted(m.split(4))).isTrue();
        assertThat(splits(m)).containsExactly(0, 1, 2, 3, 4, 5);
        // the cut corner's b side runs at −129° against a's −90°: heterogeneous; the rest of the left side is not
        assertThat(homogeneous(m)).containsExactly(true, true, true, false, true);
    }

    /** A b vertex piled onto an a vertex that an earlier b vertex already took leaves an empty subset. */
    @Test
    void moreBVerticesThanTheArcAllowsGiveEmptySubsets() {
        Coordinate[] a = ring("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Coordinate[] b = ring("POLYGON ((0 0, 10 0, 10.2 10, 10 10.2, 0 10, 0 0))");
        SideMatching m = SideMatcher.match(a, b, 1, 20);
        int[] s = splits(m);
        int empty = 0;
        for (int j = 0; j < m.sizeB(); j++) {
            assertThat(s[j + 1]).isGreaterThanOrEqualTo(s[j]);
            if (s[j + 1] == s[j]) {
                empty++;
            }
        }
        assertThat(empty).isEqualTo(1);
        assertThat(s[m.sizeB()]).isEqualTo(m.sizeA());
    }

    /**
     * The b vertices that keep a shared split point, against the rule written out with a map from position to holder
     * (as the matcher had it): the first there keeps it unless a later one is strictly closer, the start pair always
     * keeps 0.0. Random positions with many ties, rings both below and above the insertion-sort limit, the start
     * pair anywhere.
     */
    @Test
    void sharedSplitPointsGoToTheClosestAsByTheMapRule() {
        java.util.Random random = new java.util.Random(13);
        for (int round = 0; round < 2_000; round++) {
            int m = 1 + random.nextInt(round % 2 == 0 ? 12 : 150);
            double[] t = new double[m];
            double[] dist = new double[m];
            for (int jj = 1; jj < m; jj++) {
                t[jj] = random.nextInt(4) == 0 ? 0.0 : random.nextInt(1 + m / 3) * 0.5;
            }
            for (int j = 0; j < m; j++) {
                dist[j] = random.nextInt(5) * 0.25; // ties in distance too
            }
            int j0 = random.nextInt(m);
            java.util.Map<Double, Integer> closest = new java.util.HashMap<>();
            closest.put(0.0, 0);
            for (int jj = 1; jj < m; jj++) {
                Integer other = closest.get(t[jj]);
                if (other == null || (other != 0 && dist[(j0 + jj) % m] < dist[(j0 + other) % m])) {
                    closest.put(t[jj], jj);
                }
            }
            int[] expected = closest.values().stream().mapToInt(Integer::intValue).sorted().toArray();
            assertThat(SideMatcher.closestPerPosition(t, dist, j0)).as("round %d, m %d", round, m)
                    .containsExactly(expected);
        }
    }

    @Test
    void longestIncreasingIsStrictAndLongest() {
        assertThat(SideMatcher.longestIncreasing(new double[] {})).isEmpty();
        assertThat(SideMatcher.longestIncreasing(new double[] {0, 1, 2, 3})).containsOnly(true);
        // 0 3 1 2 4: the run 0 1 2 4 beats 0 3 4
        assertThat(SideMatcher.longestIncreasing(new double[] {0, 3, 1, 2, 4}))
                .containsExactly(true, false, true, true, true);
        // equal values count once: 0 2 2 2 1 keeps 0 and one 2 (or 0 1), never three 2s
        boolean[] piled = SideMatcher.longestIncreasing(new double[] {0, 2, 2, 2, 1});
        int kept = 0;
        for (boolean k : piled) {
            kept += k ? 1 : 0;
        }
        assertThat(kept).isEqualTo(2);
        assertThat(piled[0]).isTrue();
        assertThat(SideMatcher.longestIncreasing(new double[] {5, 4, 3, 2})).containsOnlyOnce(true);
    }

    @Test
    void dominantRotationOfATurnedSquare() {
        Coordinate[] a = ring("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        double t = Math.toRadians(30);
        Coordinate[] b = turned(a, t);
        assertThat(SideMatcher.dominantRotation(a, b)).isCloseTo(t, within(1e-12));
        // modulo 90°: a square turned by 60° is one turned by −30°
        assertThat(SideMatcher.dominantRotation(a, turned(a, Math.toRadians(60))))
                .isCloseTo(Math.toRadians(-30), within(1e-12));
        // not mostly rectilinear (a hexagon): no dominant orientation, no rotation
        assertThat(SideMatcher.dominantRotation(ring("POLYGON ((0 0, 2 0, 3 1.7, 2 3.4, 0 3.4, -1 1.7, 0 0))"), b))
                .isZero();
    }

    private static Coordinate[] turned(Coordinate[] r, double t) {
        Coordinate[] out = new Coordinate[r.length];
        for (int i = 0; i < r.length; i++) {
            Coordinate c = r[i];
            out[i] = new Coordinate(c.x * Math.cos(t) - c.y * Math.sin(t), c.x * Math.sin(t) + c.y * Math.cos(t));
        }
        return out;
    }

    @Test
    void badRingsAreRefusedWithWhatIsWrong() {
        Coordinate[] ccw = ring("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Coordinate[] cw = {ccw[0], ccw[3], ccw[2], ccw[1]};
        assertThatThrownBy(() -> SideMatcher.match(cw, ccw, 1, 20)).hasMessageContaining("counter-clockwise");
        Coordinate[] closed = {ccw[0], ccw[1], ccw[2], ccw[3], ccw[0]};
        assertThatThrownBy(() -> SideMatcher.match(closed, ccw, 1, 20)).hasMessageContaining("repeats vertex");
        assertThatThrownBy(() -> new SideMatcher(0, 20)).hasMessageContaining("radius");
        assertThatThrownBy(() -> new SideMatcher(1, 90)).hasMessageContaining("Angle tolerance");
    }

    /** wrap as it is defined, by IEEEremainder (the reference for the shortcut it takes). */
    private static double wrapByRemainder(double angle) {
        double w = Math.IEEEremainder(angle, 2 * Math.PI);
        return w <= -Math.PI ? w + 2 * Math.PI : w;
    }

    /**
     * wrap gives IEEEremainder's value to the bit (its shortcut for |angle| in (π, 3π) included) at the edges of
     * that range, their neighbouring doubles, ±0, ±2π (where the remainder's sign follows the angle), ±3π (a tie),
     * beyond, and on a seeded sweep of (−5π, 5π).
     */
    @Test
    void wrapIsIeeeRemainderToTheBit() {
        java.util.List<Double> angles = new java.util.ArrayList<>();
        double pi = Math.PI;
        for (double edge : new double[] {0, pi, 2 * pi, 3 * pi, 2 * pi + pi, 4 * pi, 5 * pi, 1e300}) {
            for (double e : new double[] {edge, -edge}) {
                angles.add(e);
                angles.add(Math.nextUp(e));
                angles.add(Math.nextDown(e));
            }
        }
        angles.add(Double.NaN);
        angles.add(Double.POSITIVE_INFINITY);
        java.util.Random random = new java.util.Random(13);
        for (int k = 0; k < 100_000; k++) {
            angles.add((random.nextDouble() * 10 - 5) * pi);
        }
        for (double a : angles) {
            assertThat(Double.doubleToRawLongBits(SideMatcher.wrap(a))).as("wrap(" + a + ")")
                    .isEqualTo(Double.doubleToRawLongBits(wrapByRemainder(a)));
        }
    }

    /**
     * The sides' lengths and directions the matching hands on are those of its vertices, to the bit: lengthA(i) the
     * distance of vertices i and i + 1, directionA(i) the atan2 direction of the whole side of a that side i lies on
     * (split pieces share it), lengthB and directionB b's; on every shell pair of the real set, whose matchings
     * cut sides at split points.
     */
    @Test
    void sideLengthsAndDirectionsAreTheVertices() {
        int inserted = 0;
        for (org.tafbm.testdata.NlsPairs.Pair p : org.tafbm.testdata.NlsPairs.all()) {
            Coordinate[] a = Rings.cleanCcw(p.detailed().getExteriorRing());
            Coordinate[] b = Rings.cleanCcw(p.generalized().getExteriorRing());
            SideMatching m = SideMatcher.match(a, b, 0.5 * Math.sqrt(p.generalized().getArea()), 20);
            int na = m.sizeA();
            for (int i = 0; i < na; i++) {
                Coordinate s = a[m.sourceSideA(i)];
                Coordinate e = a[(m.sourceSideA(i) + 1) % a.length];
                assertThat(m.lengthA(i)).as(p.id() + " side " + i)
                        .isEqualTo(m.vertexA(i).distance(m.vertexA((i + 1) % na)));
                assertThat(Double.doubleToRawLongBits(m.directionA(i))).as(p.id() + " side " + i)
                        .isEqualTo(Double.doubleToRawLongBits(Math.atan2(e.y - s.y, e.x - s.x)));
                inserted += m.isInserted(i) ? 1 : 0;
            }
            for (int j = 0; j < m.sizeB(); j++) {
                Coordinate s = m.vertexB(j);
                Coordinate e = m.vertexB((j + 1) % m.sizeB());
                assertThat(m.lengthB(j)).isEqualTo(s.distance(e));
                assertThat(Double.doubleToRawLongBits(m.directionB(j)))
                        .isEqualTo(Double.doubleToRawLongBits(Math.atan2(e.y - s.y, e.x - s.x)));
            }
        }
        assertThat(inserted).isPositive();
    }
}
