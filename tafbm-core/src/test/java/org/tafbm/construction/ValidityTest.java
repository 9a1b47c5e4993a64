package org.tafbm.construction;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.internal.Rings;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/** The fast validity test against JTS's IsValidOp on the cases where rings meet, cross or nest. */
class ValidityTest {
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "hole inside | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))",
        "two holes | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2), (6 6, 6 8, 8 8, 8 6, 6 6))",
        "hole crossing the shell | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (8 2, 8 4, 12 4, 12 2, 8 2))",
        "hole outside | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (12 2, 12 4, 14 4, 14 2, 12 2))",
        "holes overlapping | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 5, 5 5, 5 2, 2 2), (4 4, 4 7, 7 7, 7 4, 4 4))",
        "hole in a hole | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 1 9, 9 9, 9 1, 1 1), (3 3, 3 5, 5 5, 5 3, 3 3))",
        "self-crossing hole | POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 4 4, 4 2, 2 4, 2 2))",
        "bow-tie shell | POLYGON ((0 0, 10 10, 10 0, 0 10, 0 0))"})
    void agreesWithIsValidOp(String name, String wkt) {
        Polygon p = Shapes.polygon(wkt);
        Coordinate[] shell = Rings.closed(Rings.cleanCcw(p.getExteriorRing()), true);
        Coordinate[][] holes = new Coordinate[p.getNumInteriorRing()][];
        for (int i = 0; i < holes.length; i++) {
            holes[i] = Rings.closed(Rings.cleanCcw(p.getInteriorRingN(i)), false);
        }
        assertThat(Validity.isValidPolygon(shell, holes, NlsPairs.FACTORY)).as(name).isEqualTo(IsValidOp.isValid(p));
    }

    /** Rings tested against IsValidOp by {@link #agreesWithIsValidOpOnRandomRings}. */
    static final int RANDOM_RINGS = 30_000;

    /**
     * The claim of {@link Validity}'s javadoc, measured: random closed rings of 3 to 12 vertices on a 5 × 5 grid
     * (so touching, collinear and overlapping sides are common), made counter-clockwise. Without consecutive
     * repeated points the fast test agrees with IsValidOp on every one; with them it rejects the ring (stricter
     * than JTS, never looser). Seeded: the same rings on every run.
     */
    @Test
    void agreesWithIsValidOpOnRandomRings() {
        Random random = new Random(20_170_173);
        GeometryFactory f = NlsPairs.FACTORY;
        int simple = 0;
        int notSimple = 0;
        int repeated = 0;
        for (int k = 0; k < RANDOM_RINGS; k++) {
            Coordinate[] r = randomRing(random, 3 + random.nextInt(10));
            if (Rings.signedArea(r) < 0) {
                reverse(r);
            }
            boolean fast = Validity.isSimpleCcwRing(r);
            boolean jts = IsValidOp.isValid(f.createPolygon(r));
            if (hasConsecutiveRepeat(r)) {
                repeated++;
                assertThat(fast).as("ring %d with a repeated point", k).isFalse();
                continue;
            }
            assertThat(fast).as("ring %d: %s", k, f.createLineString(r)).isEqualTo(jts);
            if (jts) {
                simple++;
            } else {
                notSimple++;
            }
        }
        // both verdicts are well represented, so the agreement says something
        assertThat(simple).isGreaterThan(3_000);
        assertThat(notSimple).isGreaterThan(3_000);
        assertThat(repeated).isGreaterThan(1_000);
    }

    /**
     * With holes the fast polygon test is stricter than IsValidOp (rings touching at a point are rejected), never
     * looser: a random grid hole in a square shell, where the fast test says valid, JTS says valid too.
     */
    @Test
    void neverPassesAPolygonIsValidOpRejects() {
        Random random = new Random(173);
        GeometryFactory f = NlsPairs.FACTORY;
        Coordinate[] shell = Rings.closed(new Coordinate[] {new Coordinate(-1, -1), new Coordinate(5, -1),
            new Coordinate(5, 5), new Coordinate(-1, 5)}, true);
        int valid = 0;
        for (int k = 0; k < RANDOM_RINGS / 2; k++) {
            Coordinate[] hole = randomRing(random, 3 + random.nextInt(6));
            if (Rings.signedArea(hole) > 0) {
                reverse(hole);
            }
            Coordinate[] other = randomRing(random, 3 + random.nextInt(4));
            if (Rings.signedArea(other) > 0) {
                reverse(other);
            }
            Coordinate[][] holes = {hole, other};
            if (Validity.isValidPolygon(shell, holes, f)) {
                valid++;
                Polygon p = f.createPolygon(f.createLinearRing(shell),
                        new LinearRing[] {f.createLinearRing(hole), f.createLinearRing(other)});
                assertThat(IsValidOp.isValid(p)).as("polygon %d: %s", k, p).isTrue();
            }
        }
        assertThat(valid).isGreaterThan(150);
    }

    /**
     * The indexed tests make the pairwise scan's decisions: on the random grid rings of
     * {@link #agreesWithIsValidOpOnRandomRings} (repeated points included) and on larger random grid rings, where
     * the packed R-tree has several levels.
     */
    @Test
    void indexedSimplicityAgreesWithTheScan() {
        Random random = new Random(20_170_173);
        int simple = 0;
        for (int k = 0; k < RANDOM_RINGS; k++) {
            Coordinate[] r = randomRing(random, 3 + random.nextInt(10));
            assertThat(Validity.isSimpleIndexed(r)).as("ring %d", k).isEqualTo(Validity.isSimple(r));
        }
        for (int k = 0; k < 300; k++) {
            Coordinate[] r = k % 2 == 0 ? randomRing(random, 20 + random.nextInt(600), 60) : walk(random, 300 + k);
            boolean scan = Validity.isSimple(r);
            simple += scan ? 1 : 0;
            assertThat(Validity.isSimpleIndexed(r)).as("large ring %d", k).isEqualTo(scan);
        }
        assertThat(simple).isGreaterThan(60); // the combs left alone, and a few moved; the random rings all cross
    }

    /**
     * The indexed polygon test makes the pairwise scan's decisions on random shells with many random holes (holes
     * touching, crossing, nesting and outside all common), and the public test above the scan limit answers
     * exactly what IsValidOp does.
     */
    @Test
    void indexedPolygonTestAgreesWithTheScanAndLargePolygonsWithIsValidOp() {
        Random random = new Random(4_173);
        GeometryFactory f = NlsPairs.FACTORY;
        int valid = 0;
        int large = 0;
        for (int k = 0; k < 3_000; k++) {
            Coordinate[] shell = k % 3 == 0 ? walk(random, 40 + random.nextInt(300)) : square(0, 0, 24.5);
            if (Rings.signedArea(shell) < 0) {
                reverse(shell);
            }
            Coordinate[][] holes = randomHoles(random, 1 + random.nextInt(k % 5 == 0 ? 120 : 12));
            boolean scan = Validity.isValidPolygonScan(shell, holes);
            assertThat(Validity.isValidPolygonIndexed(shell, holes)).as("polygon %d", k).isEqualTo(scan);
            valid += scan ? 1 : 0;
            int total = shell.length;
            for (Coordinate[] h : holes) {
                total += h.length;
            }
            if (total > Validity.SCAN_LIMIT + 1 + holes.length) {
                large++;
                LinearRing[] rings = new LinearRing[holes.length];
                for (int i = 0; i < holes.length; i++) {
                    rings[i] = f.createLinearRing(holes[i]);
                }
                boolean jts = IsValidOp.isValid(f.createPolygon(f.createLinearRing(shell), rings));
                assertThat(Validity.isValidPolygon(shell, holes, f)).as("large polygon %d", k).isEqualTo(jts);
            }
        }
        assertThat(valid).isGreaterThan(300);
        assertThat(large).isGreaterThan(300);
    }

    /** The index's point location is PointLocation.isInRing's, on random points, vertices and side midpoints. */
    @Test
    void indexedPointLocationAgreesWithIsInRing() {
        Random random = new Random(2_017);
        for (int k = 0; k < 2_000; k++) {
            Coordinate[] r = k % 2 == 0 ? randomRing(random, 3 + random.nextInt(40), 8) : walk(random, 50);
            RingIndex index = RingIndex.of(r);
            for (int q = 0; q < 20; q++) {
                Coordinate p = switch (q % 3) {
                    case 0 -> new Coordinate(random.nextInt(17) / 2.0 - 0.5, random.nextInt(17) / 2.0 - 0.5);
                    case 1 -> r[random.nextInt(r.length)].copy();
                    default -> {
                        int i = random.nextInt(r.length - 1);
                        yield new Coordinate((r[i].x + r[i + 1].x) / 2, (r[i].y + r[i + 1].y) / 2);
                    }
                };
                assertThat(index.inRing(p, 0)).as("ring %d, point %s", k, p)
                        .isEqualTo(org.locationtech.jts.algorithm.PointLocation.isInRing(p, r));
            }
        }
    }

    /**
     * RingSet fits holes one at a time with the scan's decision on the shell, the holes added and the new one;
     * holes that fit are added, as the repair does.
     */
    @Test
    void ringSetAgreesWithTheScanHoleByHole() {
        Random random = new Random(11);
        int added = 0;
        int refused = 0;
        for (int k = 0; k < 300; k++) {
            Coordinate[] shell = k % 2 == 0 ? square(0, 0, 24) : walk(random, 300);
            if (Rings.signedArea(shell) < 0) {
                reverse(shell);
            }
            Coordinate[][] candidates = randomHoles(random, 40);
            RingSet set = RingSet.of(shell, candidates.length);
            java.util.List<Coordinate[]> kept = new java.util.ArrayList<>();
            for (Coordinate[] h : candidates) {
                Coordinate[][] rings = kept.toArray(new Coordinate[kept.size() + 1][]);
                rings[kept.size()] = h;
                boolean scan = Validity.isValidPolygonScan(shell, rings);
                assertThat(set.fits(h)).as("set %d, hole %d", k, kept.size()).isEqualTo(scan);
                if (scan) {
                    set.add(h);
                    kept.add(h);
                    added++;
                } else {
                    refused++;
                }
            }
            assertThat(set.holes()).isEqualTo(kept.size());
        }
        assertThat(added).isGreaterThan(2_000);
        assertThat(refused).isGreaterThan(2_000);
    }

    /**
     * ringsMeet pairs only the sides of s that reach into r's envelope with r's sides: the decision of testing
     * every pair of sides (written out here), on random grid rings that touch, cross, nest and lie apart.
     */
    @Test
    void ringsMeetIsTheAllPairsDecision() {
        Random random = new Random(1_313);
        int meet = 0;
        int apart = 0;
        for (int k = 0; k < 20_000; k++) {
            Coordinate[] r = k % 2 == 0 ? randomRing(random, 3 + random.nextInt(8), 12)
                    : square(random.nextInt(12), random.nextInt(12), 1 + random.nextInt(4));
            Coordinate[] s = k % 3 == 0 ? walk(random, 40) : randomRing(random, 3 + random.nextInt(8), 12);
            boolean all = false;
            for (int i = 0; i + 1 < r.length && !all; i++) {
                for (int j = 0; j + 1 < s.length && !all; j++) {
                    all = Validity.intersects(r[i], r[i + 1], s[j], s[j + 1]);
                }
            }
            assertThat(Validity.ringsMeet(r, s)).as("rings %d", k).isEqualTo(all);
            meet += all ? 1 : 0;
            apart += all ? 0 : 1;
        }
        assertThat(meet).isGreaterThan(2_000);
        assertThat(apart).isGreaterThan(2_000);
    }

    /**
     * The polygon test for a shell and leading holes the caller has found simple skips their scans and decides as
     * the full test does: random simple shells (squares and combs) with random holes, the first of them simple
     * ones, below and above the scan limit.
     */
    @Test
    void polygonTestWithKnownSimpleRingsIsTheFullDecision() {
        Random random = new Random(2_026);
        GeometryFactory f = NlsPairs.FACTORY;
        int valid = 0;
        int invalid = 0;
        for (int k = 0; k < 3_000; k++) {
            Coordinate[] shell = k % 3 == 0 ? comb(random, 20 + random.nextInt(200)) : square(0, 0, 24.5);
            Coordinate[][] holes = randomHoles(random, 1 + random.nextInt(k % 5 == 0 ? 60 : 6));
            int simple = 0;
            while (simple < holes.length && Validity.isSimple(holes[simple])) {
                simple++;
            }
            int known = random.nextInt(simple + 1);
            boolean full = Validity.isValidPolygon(shell, holes, f);
            assertThat(Validity.isSimpleShell(shell, f)).as("shell %d", k).isTrue();
            assertThat(Validity.isValidPolygon(shell, holes, known, f)).as("polygon %d", k).isEqualTo(full);
            valid += full ? 1 : 0;
            invalid += full ? 0 : 1;
        }
        assertThat(valid).isGreaterThan(300);
        assertThat(invalid).isGreaterThan(300);
    }

    /**
     * The one-pass test over vertex boxes gives the full test's decision whenever every vertex is in its box, and
     * otherwise says so unless a test already failed (then the full test fails too): random grid rings, each vertex
     * with a box around it (now and then one that misses it), and the non-adjacent side pairs whose boxes meet.
     */
    @Test
    void boxedSimplicityTestIsTheFullDecision() {
        Random random = new Random(7_173);
        int simple = 0;
        int notSimple = 0;
        int outOfBox = 0;
        for (int k = 0; k < RANDOM_RINGS; k++) {
            Coordinate[] r = k % 4 == 0 ? walk(random, 20 + random.nextInt(40)) : randomRing(random, 3 + random.nextInt(10));
            if (Rings.signedArea(r) < 0) {
                reverse(r);
            }
            int n = r.length - 1;
            double[] boxes = new double[4 * n];
            for (int v = 0; v < n; v++) {
                double m = random.nextInt(3) / 2.0;
                double dx = random.nextInt(40) == 0 ? 3 : 0; // a box that misses its vertex
                boxes[4 * v] = r[v].x - m + dx;
                boxes[4 * v + 1] = r[v].y - m;
                boxes[4 * v + 2] = r[v].x + m + dx;
                boxes[4 * v + 3] = r[v].y + m;
            }
            // as a plan keeps them: floats relative to an origin, the pairs found on the decoded boxes
            double ox = r[0].x + 0.3;
            double oy = r[0].y - 0.7;
            float[] encoded = Validity.encodeBoxes(boxes, ox, oy);
            int verdict = Validity.isSimpleCcwRingInBoxes(r, ox, oy, encoded,
                    bytes(meetingPairs(Validity.decodeBoxes(encoded, ox, oy), n)));
            boolean full = Validity.isSimpleCcwRing(r);
            if (verdict == Validity.OUT_OF_BOX) {
                outOfBox++;
                boolean missed = false;
                for (int v = 0; v < n; v++) {
                    missed |= r[v].x < boxes[4 * v] || r[v].x > boxes[4 * v + 2];
                }
                assertThat(missed).as("ring %d", k).isTrue();
            } else {
                assertThat(verdict == Validity.SIMPLE).as("ring %d: %s", k, java.util.Arrays.toString(r))
                        .isEqualTo(full);
                simple += full ? 1 : 0;
                notSimple += full ? 0 : 1;
            }
        }
        assertThat(simple).isGreaterThan(2_000);
        assertThat(notSimple).isGreaterThan(2_000);
        assertThat(outOfBox).isGreaterThan(500);
    }

    private static byte[] bytes(int[] a) {
        byte[] b = new byte[a.length];
        for (int k = 0; k < a.length; k++) {
            b[k] = (byte) a[k];
        }
        return b;
    }

    /** Non-adjacent sides (i, j) of a ring of n vertices whose boxes (spanned by their end vertices' boxes) meet. */
    private static int[] meetingPairs(double[] box, int n) {
        java.util.List<Integer> out = new java.util.ArrayList<>();
        for (int i = 0; i < n; i++) {
            for (int j = i + 2; j < n; j++) {
                if (i == 0 && j == n - 1) {
                    continue;
                }
                int i1 = (i + 1) % n;
                int j1 = (j + 1) % n;
                boolean apart = Math.max(box[4 * j + 2], box[4 * j1 + 2]) < Math.min(box[4 * i], box[4 * i1])
                        || Math.min(box[4 * j], box[4 * j1]) > Math.max(box[4 * i + 2], box[4 * i1 + 2])
                        || Math.max(box[4 * j + 3], box[4 * j1 + 3]) < Math.min(box[4 * i + 1], box[4 * i1 + 1])
                        || Math.min(box[4 * j + 1], box[4 * j1 + 1]) > Math.max(box[4 * i + 3], box[4 * i1 + 3]);
                if (!apart) {
                    out.add(i);
                    out.add(j);
                }
            }
        }
        return out.stream().mapToInt(Integer::intValue).toArray();
    }

    /** A simple counter-clockwise comb of about n vertices ({@link #walk} without the moved vertex). */
    private static Coordinate[] comb(Random random, int n) {
        Coordinate[] c;
        do {
            c = walk(random, n);
        } while (!Validity.isSimpleCcwRing(c));
        return c;
    }

    /** Random holes on a half-unit grid inside [0, 24]²: squares, triangles and now and then a random ring. */
    private static Coordinate[][] randomHoles(Random random, int count) {
        Coordinate[][] holes = new Coordinate[count][];
        for (int i = 0; i < count; i++) {
            double x = random.nextInt(48) / 2.0;
            double y = random.nextInt(48) / 2.0;
            double s = 0.5 + random.nextInt(4) / 2.0;
            Coordinate[] h = switch (random.nextInt(4)) {
                case 0, 1 -> square(x, y, s);
                case 2 -> new Coordinate[] {new Coordinate(x, y), new Coordinate(x + s, y), new Coordinate(x, y + s),
                    new Coordinate(x, y)};
                default -> randomRing(random, 3 + random.nextInt(5), 24);
            };
            if (Rings.signedArea(h) > 0) {
                reverse(h);
            }
            holes[i] = h;
        }
        return holes;
    }

    private static Coordinate[] square(double x, double y, double s) {
        return new Coordinate[] {new Coordinate(x, y), new Coordinate(x + s, y), new Coordinate(x + s, y + s),
            new Coordinate(x, y + s), new Coordinate(x, y)};
    }

    /**
     * A closed comb of about n vertices on the unit grid: the rectangle [0, w] × [0, 24] with teeth of random
     * heights on top, counter-clockwise and simple; every other one has one vertex moved to a random grid point
     * (mostly no longer simple, sometimes still): large rings where both verdicts occur.
     */
    private static Coordinate[] walk(Random random, int n) {
        int teeth = Math.max(12, n / 4);
        java.util.List<Coordinate> ring = new java.util.ArrayList<>();
        ring.add(new Coordinate(0, 0));
        ring.add(new Coordinate(2 * teeth + 1, 0));
        for (int i = teeth - 1; i >= 0; i--) {
            int h = 24 + 1 + random.nextInt(5);
            ring.add(new Coordinate(2 * i + 2, 24));
            ring.add(new Coordinate(2 * i + 2, h));
            ring.add(new Coordinate(2 * i + 1, h));
            ring.add(new Coordinate(2 * i + 1, 24));
        }
        ring.add(new Coordinate(0, 24));
        if (random.nextBoolean()) {
            int v = 1 + random.nextInt(ring.size() - 1);
            ring.set(v, new Coordinate(random.nextInt(2 * teeth + 2), random.nextInt(30)));
        }
        ring.add(ring.get(0).copy());
        return ring.toArray(new Coordinate[0]);
    }

    private static Coordinate[] randomRing(Random random, int n, int grid) {
        Coordinate[] r = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            r[i] = new Coordinate(random.nextInt(grid), random.nextInt(grid));
        }
        r[n] = r[0].copy();
        return r;
    }

    private static Coordinate[] randomRing(Random random, int n) {
        Coordinate[] r = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            r[i] = new Coordinate(random.nextInt(5), random.nextInt(5));
        }
        r[n] = r[0].copy();
        if (r[n - 1].equals2D(r[0])) {
            r[n - 1] = new Coordinate((r[0].x + 1) % 5, r[0].y); // keep it a ring JTS accepts (not A … A A)
        }
        return r;
    }

    private static boolean hasConsecutiveRepeat(Coordinate[] closed) {
        for (int i = 0; i + 1 < closed.length; i++) {
            if (closed[i].equals2D(closed[i + 1])) {
                return true;
            }
        }
        return false;
    }

    private static void reverse(Coordinate[] a) {
        for (int i = 0, j = a.length - 1; i < j; i++, j--) {
            Coordinate t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
    }
}
