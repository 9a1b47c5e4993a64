package org.tafbm.matching;

import java.util.Arrays;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.index.strtree.STRtree;

/**
 * Matches the sides of a detailed ring a to the sides of its generalized ring b (Li, Li &amp; Xie 2017,
 * section 3.3), and classifies each side of a as homogeneous or heterogeneous with its b side (eq. 7, 8).
 *
 * <p>Segmentation follows the paper: each vertex of b takes the nearest vertex of a within the radius r as a
 * split point, and the split points cut a into N_b subsets, subset j going to b's side j. The paper leaves
 * open what happens when this breaks; the rules here:
 * <ul>
 *   <li><b>Start pair.</b> The b vertex closest to its a split point (P1 of section 4.1) starts both rings,
 *       so the segmentation is anchored where a and b agree best.</li>
 *   <li><b>Cyclic order.</b> Nearest-vertex assignment can map b vertices out of order, or several onto one a
 *       vertex (then only the closest of them keeps it). The split points kept
 *       are a longest increasing run of their arc positions along a (a longest increasing subsequence,
 *       O(N_b log N_b)); each b vertex left out is re-placed at the nearest point of a's boundary between its
 *       neighbours' split points. The subsets are therefore always a cyclically ordered partition.</li>
 *   <li><b>No a vertex within r</b>, or re-placed: the split point is the nearest point of a's boundary (within
 *       the allowed arc); when it falls inside a side, the side is cut there into two collinear pieces. This is
 *       also how a b with more vertices than a (N_b &gt; N_a, which the paper excludes) is handled.</li>
 *   <li>Two b vertices on the same split point give an <b>empty subset</b>: that b side has no counterpart in
 *       a, and the morph grows it from nothing.</li>
 * </ul>
 *
 * <p>Classification (eq. 7, 8) compares a side's direction, turned by the rings' dominant rotation
 * ({@link #dominantRotation}), with its b side's, so a b that is turned against a by more than δ still finds its
 * homogeneous sides.
 *
 * <p>Rings are open (no closing point), counter-clockwise, without repeated points (as
 * {@code Rings.cleanCcw} gives them). Cost: O(N_a + N_b log N_a) for the nearest vertices
 * (STR-tree above 4,096 vertex pairs, plain scan below), plus the boundary projections of re-placed
 * vertices, each over the arc its neighbours allow.
 *
 * <p>Immutable and thread-safe.
 */
public final class SideMatcher {
    private static final int SCAN_LIMIT = 1 << 12;

    private final double radius;
    private final double angleTolerance;

    /**
     * @param radius r, in map units (positive)
     * @param angleToleranceDegrees δ of eq. 7, 8, in [0, 90)
     * @throws IllegalArgumentException outside those ranges
     */
    public SideMatcher(double radius, double angleToleranceDegrees) {
        if (!(radius > 0)) {
            throw new IllegalArgumentException("Match radius must be positive, not " + radius);
        }
        if (!(angleToleranceDegrees >= 0 && angleToleranceDegrees < 90)) {
            throw new IllegalArgumentException("Angle tolerance must be in [0, 90) degrees, not "
                    + angleToleranceDegrees);
        }
        this.radius = radius;
        this.angleTolerance = Math.toRadians(angleToleranceDegrees);
    }

    /** Convenience: {@code new SideMatcher(radius, δ).match(a, b)}. */
    public static SideMatching match(Coordinate[] a, Coordinate[] b, double radius, double angleToleranceDegrees) {
        return new SideMatcher(radius, angleToleranceDegrees).match(a, b);
    }

    /**
     * @param a the detailed ring: open, counter-clockwise, at least 3 distinct vertices
     * @param b the generalized ring: same
     */
    public SideMatching match(Coordinate[] a, Coordinate[] b) {
        return match(a, b, null);
    }

    /**
     * As {@link #match(Coordinate[], Coordinate[])}, with some split points given: b vertex j is split at a vertex
     * {@code forced[j]} (−1: found as usual). Given split points count as distance 0, so they win the start pair and
     * any vertex of a they share; the cyclic order repair still applies to them. A courtyard slit uses this to match
     * its walls to the other end's corridor walls.
     *
     * @throws IllegalArgumentException if forced is not null and not one entry per b vertex, or names no a vertex
     */
    public SideMatching match(Coordinate[] a, Coordinate[] b, int[] forced) {
        checkRing(a, "a");
        checkRing(b, "b");
        if (forced != null && forced.length != b.length) {
            throw new IllegalArgumentException("forced has " + forced.length + " entries for " + b.length
                    + " b vertices");
        }
        int n = a.length;
        int m = b.length;
        // each side of a's length and direction once: the arc positions, the dominant rotation and eq. 7 use them
        double[] len = new double[n];
        double[] dir = new double[n];
        sides(a, len, dir);
        double[] cum = new double[n + 1];
        for (int i = 0; i < n; i++) {
            cum[i + 1] = cum[i] + len[i];
        }
        double perimeter = cum[n];
        double eps = 1e-9 * perimeter;
        // 1. each b vertex: nearest a vertex within r, else the nearest boundary point
        double[] pos = new double[m];
        double[] dist = new double[m];
        splitPoints(a, b, cum, pos, dist);
        for (int j = 0; forced != null && j < m; j++) {
            if (forced[j] >= n) {
                throw new IllegalArgumentException("forced split " + forced[j] + " of b vertex " + j
                        + " is not a vertex of a (" + n + ")");
            }
            if (forced[j] >= 0) {
                pos[j] = cum[forced[j]];
                dist[j] = 0;
            }
        }
        // 2. the start pair: the b vertex closest to its split point (P1)
        int j0 = 0;
        for (int j = 1; j < m; j++) {
            if (dist[j] < dist[j0]) {
                j0 = j;
            }
        }
        double origin = pos[j0];
        double[] t = new double[m];
        for (int jj = 0; jj < m; jj++) {
            double v = pos[next(j0 + jj - 1, m)] - origin;
            if (v < 0) {
                v += perimeter;
            }
            if (v >= perimeter - eps) {
                v = jj == 0 ? 0 : perimeter - eps; // numerically at the start: keep order, place at the end
            }
            t[jj] = jj == 0 ? 0 : v;
        }
        // 3. keep a longest increasing run; re-place the others between their neighbours
        placeOutOfRun(a, b, cum, j0, origin, t, keepRun(t, dist, j0));
        return build(a, b, cum, len, dir, j0, origin, t, eps);
    }

    /** Per side of r (from vertex i to the next): its length and its direction, as atan2 gives it. */
    private static void sides(Coordinate[] r, double[] len, double[] dir) {
        for (int i = 0; i < r.length; i++) {
            Coordinate p = r[i];
            Coordinate q = r[next(i, r.length)];
            len[i] = p.distance(q);
            dir[i] = Math.atan2(q.y - p.y, q.x - p.x);
        }
    }

    /** Per b vertex, the arc position on a of its split point and its distance to it (step 1 of the class doc). */
    private void splitPoints(Coordinate[] a, Coordinate[] b, double[] cum, double[] pos, double[] dist) {
        int[] nearest = nearestVertices(a, b);
        for (int j = 0; j < b.length; j++) {
            int i = nearest[j];
            double d = a[i].distance(b[j]);
            if (d <= radius) {
                pos[j] = cum[i];
                dist[j] = d;
            } else {
                double[] pd = project(a, cum, b[j], 0, cum[a.length]);
                pos[j] = pd[0];
                dist[j] = pd[1];
            }
        }
    }

    /**
     * Re-places each b vertex left out of the kept run at the nearest point of a's boundary between its
     * neighbours' split points, so the positions t (relative to the origin, b from the start pair) increase.
     */
    private static void placeOutOfRun(Coordinate[] a, Coordinate[] b, double[] cum, int j0, double origin,
            double[] t, boolean[] keep) {
        int m = t.length;
        double perimeter = cum[a.length];
        double lower = 0;
        for (int jj = 1; jj < m; jj++) {
            if (keep[jj] && t[jj] >= lower) {
                lower = t[jj];
                continue;
            }
            double upper = perimeter;
            for (int next = jj + 1; next < m; next++) {
                if (keep[next]) {
                    upper = t[next];
                    break;
                }
            }
            if (upper < lower) {
                upper = lower;
            }
            double[] pd = project(a, cum, b[(j0 + jj) % m], origin + lower, origin + upper);
            t[jj] = Math.max(lower, Math.min(upper, pd[0] - origin));
            lower = t[jj];
        }
    }

    /** (i + 1) mod n for −1 &le; i &lt; 2n − 1, without a division. */
    private static int next(int i, int n) {
        return i + 1 < n ? i + 1 : i + 1 - n;
    }

    private static void checkRing(Coordinate[] r, String what) {
        if (r == null || r.length < 3) {
            throw new IllegalArgumentException("Ring " + what + " needs at least 3 vertices");
        }
        for (int i = 0; i < r.length; i++) {
            if (r[i].equals2D(r[next(i, r.length)])) {
                throw new IllegalArgumentException("Ring " + what + " repeats vertex " + i
                        + " (or is closed): give it open and without repeated points, as Rings.cleanCcw does");
            }
        }
        if (!(org.tafbm.internal.Rings.signedArea(r) > 0)) {
            throw new IllegalArgumentException("Ring " + what + " must be counter-clockwise with positive area");
        }
    }

    private SideMatching build(Coordinate[] a, Coordinate[] b, double[] cum, double[] lenA, double[] dirA, int j0,
            double origin, double[] t, double eps) {
        int m = b.length;
        Cut cut = Cut.of(a, cum, origin, t, eps);
        Coordinate[] bv = new Coordinate[m];
        for (int j = 0; j < m; j++) {
            bv[j] = b[next(j0 + j - 1, m)].copy();
        }
        int na = cut.vertices.length;
        int[] subset = new int[na];
        boolean[] hom = new boolean[na];
        double[] lenB = new double[m];
        double[] dirB = new double[m];
        sides(bv, lenB, dirB);
        double rotation = dominantRotation(orientation(lenA, dirA), orientation(lenB, dirB));
        for (int j = 0; j < m; j++) {
            int end = j + 1 < m ? cut.split[j + 1] : na;
            double beta = dirB[j];
            for (int i = cut.split[j]; i < end; i++) {
                subset[i] = j;
                double alpha = dirA[cut.source[i]];
                hom[i] = Math.abs(wrap(alpha + rotation - beta)) <= angleTolerance; // eq. 7, after rotation
            }
        }
        return new SideMatching(cut.vertices, cut.source, cut.inserted, bv, j0, cut.split, subset, hom, rotation,
                new double[][] {pieceLengths(cut, lenA), pieceDirections(cut, dirA), lenB, dirB});
    }

    /**
     * Each side of the cut ring's length, its vertices' distance: a's side's where neither end is a split point
     * inserted inside a side (then the piece is that whole side, between the same two vertices of a).
     */
    private static double[] pieceLengths(Cut cut, double[] lenA) {
        int na = cut.vertices.length;
        double[] len = new double[na];
        for (int i = 0; i < na; i++) {
            int next = i + 1 < na ? i + 1 : 0;
            len[i] = !cut.inserted[i] && !cut.inserted[next] ? lenA[cut.source[i]]
                    : cut.vertices[i].distance(cut.vertices[next]);
        }
        return len;
    }

    /** Each side of the cut ring's direction: that of the side of a it lies on, from a's vertex to the next. */
    private static double[] pieceDirections(Cut cut, double[] dirA) {
        int na = cut.vertices.length;
        double[] dir = new double[na];
        for (int i = 0; i < na; i++) {
            dir[i] = dirA[cut.source[i]];
        }
        return dir;
    }

    /**
     * a's ring cut at the split points: its vertices from the origin on, with the split points that fall inside
     * a side inserted, the side of a each piece lies on, and per b vertex (from the start pair) the index of its
     * split point.
     */
    private static final class Cut {
        final Coordinate[] vertices;
        final int[] source;
        final boolean[] inserted;
        final int[] split;

        private Cut(Coordinate[] vertices, int[] source, boolean[] inserted, int size, int[] split) {
            this.vertices = Arrays.copyOf(vertices, size);
            this.source = Arrays.copyOf(source, size);
            this.inserted = Arrays.copyOf(inserted, size);
            this.split = split;
        }

        /** @param t the split points' arc positions relative to the origin, increasing */
        static Cut of(Coordinate[] a, double[] cum, double origin, double[] t, double eps) {
            int n = a.length;
            int m = t.length;
            double perimeter = cum[n];
            double[] rel = new double[n];
            int first = relativeArcs(cum, origin, eps, rel);
            // at most the origin, every vertex of a and every split point
            Coordinate[] verts = new Coordinate[n + m + 1];
            int[] source = new int[n + m + 1];
            boolean[] inserted = new boolean[n + m + 1];
            double[] at = new double[n + m + 1];
            int size = 0;
            int[] split = new int[m];
            int jj = 0;
            // origin itself may lie inside a side: the side just before the first vertex
            int prevSide = (first - 1 + n) % n;
            if (rel[first] > eps) {
                verts[size] = pointAt(a, cum, prevSide, origin);
                source[size] = prevSide;
                inserted[size] = true;
                at[size++] = 0.0;
            }
            for (int step = 0; step <= n; step++) {
                double vr = step < n ? rel[next(first + step - 1, n)] : perimeter;
                // split points strictly before this vertex, inserted inside the side that leads to it
                while (jj < m && t[jj] < vr - eps) {
                    double tj = t[jj];
                    if (size > 0 && Math.abs(at[size - 1] - tj) <= eps) {
                        split[jj++] = size - 1;
                        continue;
                    }
                    int carrier = (first + step - 1 + n) % n;
                    verts[size] = pointAt(a, cum, carrier, origin + tj);
                    source[size] = carrier;
                    inserted[size] = true;
                    at[size++] = tj;
                    split[jj++] = size - 1;
                }
                if (step == n) {
                    break;
                }
                int side = next(first + step - 1, n);
                verts[size] = a[side].copy();
                source[size] = side;
                inserted[size] = false;
                at[size++] = vr;
                while (jj < m && Math.abs(t[jj] - vr) <= eps) {
                    split[jj++] = size - 1;
                }
            }
            while (jj < m) {
                split[jj++] = size; // at the very end of the ring: empty tail subsets
            }
            return new Cut(verts, source, inserted, size, split);
        }

        /** a's vertices' arc positions relative to the origin (into rel); returns the first vertex from it. */
        private static int relativeArcs(double[] cum, double origin, double eps, double[] rel) {
            int n = rel.length;
            double perimeter = cum[n];
            int first = 0;
            double bestRel = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                double r = cum[i] - origin;
                if (r < -eps) {
                    r += perimeter;
                }
                if (Math.abs(r) <= eps || Math.abs(r - perimeter) <= eps) {
                    r = 0;
                }
                rel[i] = r;
                if (r < bestRel) {
                    bestRel = r;
                    first = i;
                }
            }
            return first;
        }
    }

    /** How strongly a ring must be four-fold oriented (|Σ l·e^{4iθ}| / Σ l) to have a dominant orientation. */
    static final double ORIENTED = 0.8;

    /**
     * The rotation from a to b of two mostly rectilinear rings: the difference of their dominant orientations
     * modulo 90° (each the length-weighted mean of 4θ over the sides, divided by 4), in (−45°, 45°]; 0 when either
     * ring is not mostly rectilinear. Comparing a's sides with b's after this rotation keeps the homogeneous test of
     * eq. 7 meaningful when b is turned against a by more than δ (another source, a re-squared generalization).
     */
    public static double dominantRotation(Coordinate[] a, Coordinate[] b) {
        return dominantRotation(orientation(a), orientation(b));
    }

    /** {@link #dominantRotation(Coordinate[], Coordinate[])} from the rings' {@link #orientation}s. */
    private static double dominantRotation(double[] oa, double[] ob) {
        if (oa[1] < ORIENTED || ob[1] < ORIENTED) {
            return 0;
        }
        double d = ob[0] - oa[0];
        double q = Math.PI / 2;
        d = d - q * Math.rint(d / q);
        return d;
    }

    /** {dominant orientation in radians modulo 90°, strength in [0, 1]}. */
    private static double[] orientation(Coordinate[] r) {
        double[] len = new double[r.length];
        double[] dir = new double[r.length];
        sides(r, len, dir);
        return orientation(len, dir);
    }

    /** {@link #orientation(Coordinate[])} from the ring's side lengths and directions ({@link #sides}). */
    private static double[] orientation(double[] len, double[] dir) {
        double c = 0;
        double s = 0;
        double total = 0;
        for (int i = 0; i < len.length; i++) {
            double l = len[i];
            double t = 4 * dir[i];
            c += l * Math.cos(t);
            s += l * Math.sin(t);
            total += l;
        }
        return new double[] {Math.atan2(s, c) / 4, total > 0 ? Math.hypot(c, s) / total : 0};
    }

    /** An angle wrapped into (−π, π]. */
    public static double wrap(double angle) {
        double w;
        double a = Math.abs(angle);
        if (a <= Math.PI) {
            w = angle; // IEEEremainder's quotient rounds to 0 (a tie at |angle| = π to the even 0): angle itself
        } else if (a <= 4 * Math.PI && a - 2 * Math.PI < Math.PI && a != 2 * Math.PI) {
            // the quotient rounds to ±1, and the remainder angle ∓ 2π is exact (Sterbenz: π < a ≤ 2·2π), so this
            // is IEEEremainder's value without its cost (a native call); at a = 2π its sign would differ
            double d = a - 2 * Math.PI;
            w = angle > 0 ? d : -d;
        } else {
            w = Math.IEEEremainder(angle, 2 * Math.PI);
        }
        return w <= -Math.PI ? w + 2 * Math.PI : w;
    }

    private static Coordinate pointAt(Coordinate[] a, double[] cum, int side, double absArc) {
        int n = a.length;
        double perimeter = cum[n];
        double s = absArc % perimeter;
        if (s < 0) {
            s += perimeter;
        }
        double len = cum[side + 1] - cum[side];
        double f = len > 0 ? (s - cum[side]) / len : 0;
        if (f < 0) {
            f += perimeter / len; // the arc wrapped past the start of the ring
        }
        f = Math.max(0, Math.min(1, f));
        Coordinate p = a[side];
        Coordinate q = a[(side + 1) % n];
        return new Coordinate(p.x + f * (q.x - p.x), p.y + f * (q.y - p.y));
    }

    /**
     * The nearest point of a's boundary to c between absolute arc positions from and to (to may exceed the
     * perimeter: the arc wraps). Returns {absolute arc position, distance}.
     */
    private static double[] project(Coordinate[] a, double[] cum, Coordinate c, double from, double to) {
        int n = a.length;
        double perimeter = cum[n];
        double bestPos = from;
        double best = Double.POSITIVE_INFINITY;
        if (to - from <= 0) {
            Coordinate p = pointAt(a, cum, sideAt(cum, from), from);
            return new double[] {from, p.distance(c)};
        }
        // walk the sides that overlap [from, to], in absolute arc positions (possibly past one perimeter)
        double base = Math.floor(from / perimeter) * perimeter;
        int side = sideAt(cum, from - base);
        double sideStart = base + cum[side];
        for (int guard = 0; guard <= n + 1; guard++) {
            double len = cum[side + 1] - cum[side];
            double s0 = Math.max(from, sideStart);
            double s1 = Math.min(to, sideStart + len);
            if (s1 >= s0 && len > 0) {
                Coordinate p = a[side];
                Coordinate q = a[(side + 1) % n];
                double dx = q.x - p.x;
                double dy = q.y - p.y;
                double f = ((c.x - p.x) * dx + (c.y - p.y) * dy) / (len * len);
                double f0 = (s0 - sideStart) / len;
                double f1 = (s1 - sideStart) / len;
                f = Math.max(f0, Math.min(f1, f));
                double x = p.x + f * dx;
                double y = p.y + f * dy;
                double d = Math.hypot(c.x - x, c.y - y);
                if (d < best) {
                    best = d;
                    bestPos = sideStart + f * len;
                }
            }
            sideStart += len;
            if (sideStart >= to) {
                break;
            }
            side = (side + 1) % n;
        }
        return new double[] {bestPos, best};
    }

    private static int sideAt(double[] cum, double s) {
        int n = cum.length - 1;
        int k = Arrays.binarySearch(cum, 0, n, s);
        int i = k >= 0 ? k : -k - 2;
        return Math.max(0, Math.min(n - 1, i));
    }

    private static int[] nearestVertices(Coordinate[] a, Coordinate[] b) {
        int[] out = new int[b.length];
        if ((long) a.length * b.length <= SCAN_LIMIT) {
            for (int j = 0; j < b.length; j++) {
                double best = Double.POSITIVE_INFINITY;
                for (int i = 0; i < a.length; i++) {
                    double dx = a[i].x - b[j].x;
                    double dy = a[i].y - b[j].y;
                    double d = dx * dx + dy * dy;
                    if (d < best) {
                        best = d;
                        out[j] = i;
                    }
                }
            }
            return out;
        }
        STRtree tree = new STRtree();
        for (int i = 0; i < a.length; i++) {
            tree.insert(new Envelope(a[i]), i);
        }
        tree.build();
        for (int j = 0; j < b.length; j++) {
            // the query item is the b vertex itself; tree items are a's vertex indices
            Object hit = tree.nearestNeighbour(new Envelope(b[j]), b[j],
                    (x, y) -> point(a, x.getItem()).distance(point(a, y.getItem())));
            out[j] = (Integer) hit;
        }
        return out;
    }

    private static Coordinate point(Coordinate[] a, Object item) {
        return item instanceof Integer i ? a[i] : (Coordinate) item;
    }

    /**
     * The split points kept as they are: of the b vertices that share one split point only the closest stays a
     * candidate (the start pair for the first), then a longest increasing run of the candidates.
     */
    private static boolean[] keepRun(double[] t, double[] dist, int j0) {
        int m = t.length;
        boolean[] keep = new boolean[m];
        if (strictlyIncreasing(t)) {
            // the usual case: no split point shared, and the run is all of them (what the search below finds)
            Arrays.fill(keep, true);
            return keep;
        }
        int[] candidates = closestPerPosition(t, dist, j0);
        double[] ct = new double[candidates.length];
        for (int k = 0; k < candidates.length; k++) {
            ct[k] = t[candidates[k]];
        }
        boolean[] run = longestIncreasing(ct);
        for (int k = 0; k < candidates.length; k++) {
            keep[candidates[k]] = run[k];
        }
        keep[0] = true;
        return keep;
    }

    /**
     * Per distinct split point (positions equal as {@code Double.equals} has them), the b vertex that keeps it: the
     * first one there, unless a later one is strictly closer, while the start pair (0, at 0.0) always keeps its
     * own; the kept indices, sorted. Sorting the indices by position's bits, then index, puts the vertices of each
     * split point together in the order the rule takes them.
     */
    static int[] closestPerPosition(double[] t, double[] dist, int j0) {
        int m = t.length;
        long[] key = new long[m];
        for (int jj = 0; jj < m; jj++) {
            key[jj] = Double.doubleToLongBits(jj == 0 ? 0.0 : t[jj]); // the start pair's is 0.0 whatever t[0] is
        }
        int[] order = byKeyThenIndex(key);
        int[] out = new int[m];
        int size = 0;
        for (int k = 0; k < m;) {
            int holder = order[k];
            int e = k + 1;
            for (; e < m && key[order[e]] == key[holder]; e++) {
                int jj = order[e];
                if (holder != 0 && dist[(j0 + jj) % m] < dist[(j0 + holder) % m]) {
                    holder = jj;
                }
            }
            out[size++] = holder;
            k = e;
        }
        int[] candidates = Arrays.copyOf(out, size);
        Arrays.sort(candidates);
        return candidates;
    }

    /**
     * The indices 0..m−1 sorted by key, then index: by insertion for up to {@value #INSERTION_LIMIT} (t is mostly
     * increasing, so nearly in order already), by a merge sort above.
     */
    private static int[] byKeyThenIndex(long[] key) {
        int m = key.length;
        int[] order = new int[m];
        if (m > INSERTION_LIMIT) {
            Integer[] boxed = new Integer[m];
            for (int i = 0; i < m; i++) {
                boxed[i] = i;
            }
            Arrays.sort(boxed, (x, y) -> key[x] != key[y] ? Long.compare(key[x], key[y]) : Integer.compare(x, y));
            for (int i = 0; i < m; i++) {
                order[i] = boxed[i];
            }
            return order;
        }
        for (int i = 0; i < m; i++) {
            int k = i;
            while (k > 0 && key[order[k - 1]] > key[i]) { // equal keys stay in index order
                order[k] = order[k - 1];
                k--;
            }
            order[k] = i;
        }
        return order;
    }

    private static final int INSERTION_LIMIT = 64;

    private static boolean strictlyIncreasing(double[] t) {
        for (int i = 1; i < t.length; i++) {
            if (!(t[i] > t[i - 1])) {
                return false;
            }
        }
        return true;
    }

    /**
     * Marks a longest strictly increasing subsequence of t (patience sorting, O(m log m)). Strict, so that several
     * b vertices piled on one a vertex count once: they would otherwise outvote a run of distinct matches.
     */
    static boolean[] longestIncreasing(double[] t) {
        int m = t.length;
        int[] tails = new int[m];
        int[] prev = new int[m];
        int len = 0;
        for (int i = 0; i < m; i++) {
            int lo = 0;
            int hi = len;
            while (lo < hi) { // first tail not below t[i]: strictly increasing runs
                int mid = (lo + hi) >>> 1;
                if (t[tails[mid]] < t[i]) {
                    lo = mid + 1;
                } else {
                    hi = mid;
                }
            }
            prev[i] = lo > 0 ? tails[lo - 1] : -1;
            tails[lo] = i;
            if (lo == len) {
                len++;
            }
        }
        boolean[] keep = new boolean[m];
        for (int i = len > 0 ? tails[len - 1] : -1; i >= 0; i = prev[i]) {
            keep[i] = true;
        }
        return keep;
    }
}
