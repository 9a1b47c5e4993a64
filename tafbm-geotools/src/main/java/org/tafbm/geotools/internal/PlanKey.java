package org.tafbm.geotools.internal;

import java.util.Arrays;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.impl.CoordinateArraySequence;
import org.locationtech.jts.geom.impl.PackedCoordinateSequence;
import org.locationtech.jts.geom.impl.PackedCoordinateSequenceFactory;

/**
 * The cache key of a pair's morph plan: the content of both geometries (type, part and ring structure, every
 * coordinate's x and y) and a context string (strategy, options, working frame). Keyed on content, not on
 * feature id, so an edited building never reuses the plan of its old shape, and two layers holding the same pair
 * share it.
 *
 * <p>The hash is a cheap polynomial over the structure, each ring's size and the bits of its first two
 * coordinates, computed once; {@link #equals} then compares
 * both geometries in full (the same class at every level, the same number of parts, rings and coordinates, and
 * every x and y bit for bit, as {@link Double#doubleToLongBits} gives them, so -0.0 differs from 0.0 and NaN
 * equals NaN), so a hash collision never hands out another building's plan. z and m are not part of the key:
 * plans are two-dimensional. The SRID is not either: the frame, which the context names, stands for the CRS.
 *
 * <p>A key made for a lookup ({@link #PlanKey}) holds the caller's geometries, no copy and no serialization;
 * {@link #detached()} makes the key that is stored, holding a copy, so that nothing done later to a drawn or
 * fetched geometry can change a cached key. When both geometries are polygonal (all that
 * {@link FeatureMorpher} plans) the copy is two flat arrays, the structure (type, parts, rings, ring sizes) and
 * every x, y in order: a warm lookup then reads the caller's vertices against one contiguous array, not a tree of
 * ten objects per key scattered over the heap among the plans (the pointer chasing was half the lookup's time
 * on the benchmark's 1,000-feature layer). It compares exactly as the geometries it was made from did: the
 * stored type is {@code Polygon} or {@code MultiPolygon} itself, parts {@code Polygon}. Other geometries are kept
 * as two-dimensional geometry copies ({@link #copy2d}). Immutable once detached. Not API.
 */
public final class PlanKey {
    private static final GeometryFactory PACKED = new GeometryFactory(PackedCoordinateSequenceFactory.DOUBLE_FACTORY);
    /** The vertices of a ring that enter the hash, from its first on. */
    private static final int HASHED_VERTICES = 2;

    /** Structure codes of a flat stored key: the geometry's class, exactly. */
    private static final int POLYGON = 1;
    private static final int MULTI_POLYGON = 2;

    /** The geometries: the caller's (lookup key) or copies (stored key of other types); null in a flat key. */
    private final Geometry detailed;
    private final Geometry generalized;
    /** Flat stored key: the structure of a, then b ({@link #flatten}); null otherwise. */
    private final int[] shape;
    /** Flat stored key: x, y of every vertex of a, then b, ring by ring; null otherwise. */
    private final double[] xy;
    private final String context;
    private final int hash;

    /** A lookup key over the caller's geometries (not copied: do not change them while the key is in use). */
    public PlanKey(Geometry detailed, Geometry generalized, String context) {
        this(detailed, generalized, null, null, context, hash(Objects.requireNonNull(detailed, "detailed"),
                Objects.requireNonNull(generalized, "generalized"), Objects.requireNonNull(context, "context")));
    }

    private PlanKey(Geometry detailed, Geometry generalized, int[] shape, double[] xy, String context, int hash) {
        this.detailed = detailed;
        this.generalized = generalized;
        this.shape = shape;
        this.xy = xy;
        this.context = context;
        this.hash = hash;
    }

    /** The same key holding a two-dimensional copy of its geometries (what the cache stores). */
    public PlanKey detached() {
        if (xy != null) {
            return this; // already a copy, and immutable
        }
        if (polygonal(detailed) && polygonal(generalized)) {
            int[] shape = new int[shapeLength(detailed) + shapeLength(generalized)];
            double[] xy = new double[2 * (detailed.getNumPoints() + generalized.getNumPoints())];
            int[] at = new int[2];
            flatten(detailed, shape, xy, at);
            flatten(generalized, shape, xy, at);
            return new PlanKey(null, null, shape, xy, context, hash);
        }
        return new PlanKey(copy2d(detailed), copy2d(generalized), null, null, context, hash);
    }

    private static boolean polygonal(Geometry g) {
        return g instanceof Polygon || g instanceof MultiPolygon;
    }

    /** The length of g's structure in {@link #flatten}'s code. */
    private static int shapeLength(Geometry g) {
        if (g instanceof Polygon p) {
            return 1 + polygonLength(p);
        }
        int n = 2;
        for (int i = 0; i < g.getNumGeometries(); i++) {
            n += polygonLength((Polygon) g.getGeometryN(i));
        }
        return n;
    }

    /** A polygon's number of holes and the size of each ring. */
    private static int polygonLength(Polygon p) {
        return 2 + p.getNumInteriorRing();
    }

    /**
     * Writes g's structure and vertices at {@code at = {shape index, xy index}}: a polygon as POLYGON, its number
     * of holes, the size of each ring (shell first); a multipolygon as MULTI_POLYGON, its number of parts, then
     * each part as a polygon without the code. Every polygon is stored as the class {@code Polygon} itself, as
     * {@link #copy2d} stores it.
     */
    private static void flatten(Geometry g, int[] shape, double[] xy, int[] at) {
        if (g instanceof Polygon p) {
            shape[at[0]++] = POLYGON;
            flattenPolygon(p, shape, xy, at);
            return;
        }
        shape[at[0]++] = MULTI_POLYGON;
        shape[at[0]++] = g.getNumGeometries();
        for (int i = 0; i < g.getNumGeometries(); i++) {
            flattenPolygon((Polygon) g.getGeometryN(i), shape, xy, at);
        }
    }

    private static void flattenPolygon(Polygon p, int[] shape, double[] xy, int[] at) {
        shape[at[0]++] = p.getNumInteriorRing();
        for (int r = -1; r < p.getNumInteriorRing(); r++) {
            CoordinateSequence s = ring(p, r);
            int n = s.size();
            shape[at[0]++] = n;
            int x = at[1];
            for (int i = 0; i < n; i++) {
                xy[x + 2 * i] = s.getX(i);
                xy[x + 2 * i + 1] = s.getY(i);
            }
            at[1] = x + 2 * n;
        }
    }

    /** This flat key against a and b (any geometries): the same test as {@link #same} on the copies. */
    private boolean matches(Geometry a, Geometry b) {
        int[] at = new int[2];
        return matches(a, at) && matches(b, at);
    }

    private boolean matches(Geometry g, int[] at) {
        if (shape[at[0]++] == POLYGON) {
            return g.getClass() == Polygon.class && matchesPolygon((Polygon) g, at);
        }
        int parts = shape[at[0]++];
        if (g.getClass() != MultiPolygon.class || g.getNumGeometries() != parts) {
            return false;
        }
        for (int i = 0; i < parts; i++) {
            Geometry part = g.getGeometryN(i);
            if (part.getClass() != Polygon.class || !matchesPolygon((Polygon) part, at)) {
                return false;
            }
        }
        return true;
    }

    private boolean matchesPolygon(Polygon p, int[] at) {
        int holes = shape[at[0]++];
        if (p.getNumInteriorRing() != holes) {
            return false;
        }
        for (int r = -1; r < holes; r++) {
            CoordinateSequence s = ring(p, r);
            int n = shape[at[0]++];
            if (s.size() != n || !same(s, xy, at[1])) {
                return false;
            }
            at[1] += 2 * n;
        }
        return true;
    }

    private static int hash(Geometry a, Geometry b, String context) {
        int h = 31 * (31 * hash(a) + hash(b)) + context.hashCode();
        // spread every bit over the low ones, which hash tables pick buckets from (MurmurHash3's finalizer)
        h = (h ^ (h >>> 16)) * 0x85EBCA6B;
        h = (h ^ (h >>> 13)) * 0xC2B2AE35;
        return h ^ (h >>> 16);
    }

    /** The hash of one geometry's type, structure and coordinates (package-private for the collision test). */
    static int hash(Geometry g) {
        int h = g.getGeometryType().hashCode();
        if (g instanceof Polygon p) {
            for (int i = -1; i < p.getNumInteriorRing(); i++) {
                h = 31 * h + hash(ring(p, i));
            }
            return 31 * h + p.getNumInteriorRing();
        }
        if (g instanceof LineString l) {
            return 31 * h + hash(l.getCoordinateSequence());
        }
        if (g instanceof Point p) {
            return 31 * h + hash(p.getCoordinateSequence());
        }
        for (int i = 0; i < g.getNumGeometries(); i++) {
            h = 31 * h + hash(g.getGeometryN(i));
        }
        return 31 * h + g.getNumGeometries();
    }

    /**
     * The ring's size and its first {@value #HASHED_VERTICES} vertices: enough to tell buildings apart (two
     * footprints rarely share a vertex, let alone two consecutive ones and every ring size of both a and b), and
     * a constant cost per ring. The first ones, not ones spread over the ring: a warm lookup is bound by memory
     * reads, and vertices next to each other are next to each other in memory, where {@link #equals} then reads
     * on (evenly spaced vertices cost a cache miss each: 0.99 µs of a 2.6 µs lookup on the benchmark's layer,
     * against 0.66 µs for reading every vertex in order). Footprints that differ only in other vertices (an
     * edited building and its old shape) share the hash, and {@link #equals} tells them apart.
     */
    private static int hash(CoordinateSequence s) {
        int n = s.size();
        int h = n;
        int k = Math.min(n, HASHED_VERTICES);
        for (int i = 0; i < k; i++) {
            h = 31 * (31 * h + Double.hashCode(s.getX(i))) + Double.hashCode(s.getY(i));
        }
        return h;
    }

    /** The same class at every level, the same structure, every x and y equal bit for bit. */
    static boolean same(Geometry a, Geometry b) {
        if (a.getClass() != b.getClass()) {
            return false;
        }
        if (a instanceof Polygon p) {
            Polygon q = (Polygon) b;
            int holes = p.getNumInteriorRing();
            if (q.getNumInteriorRing() != holes) {
                return false;
            }
            for (int i = -1; i < holes; i++) {
                if (!same(ring(p, i), ring(q, i))) {
                    return false;
                }
            }
            return true;
        }
        if (a instanceof LineString l) {
            return same(l.getCoordinateSequence(), ((LineString) b).getCoordinateSequence());
        }
        if (a instanceof Point p) {
            return same(p.getCoordinateSequence(), ((Point) b).getCoordinateSequence());
        }
        if (a.getNumGeometries() != b.getNumGeometries()) {
            return false;
        }
        for (int i = 0; i < a.getNumGeometries(); i++) {
            if (!same(a.getGeometryN(i), b.getGeometryN(i))) {
                return false;
            }
        }
        return true;
    }

    /** Ring i of the polygon: -1 the shell, 0... the holes. */
    private static CoordinateSequence ring(Polygon p, int i) {
        return (i < 0 ? p.getExteriorRing() : p.getInteriorRingN(i)).getCoordinateSequence();
    }

    private static boolean same(CoordinateSequence s, CoordinateSequence t) {
        int n = s.size();
        if (t.size() != n) {
            return false;
        }
        if (t instanceof PackedCoordinateSequence.Double p && p.getDimension() == 2) {
            return same(s, p.getRawCoordinates(), 0);
        }
        if (s instanceof PackedCoordinateSequence.Double p && p.getDimension() == 2) {
            return same(t, p.getRawCoordinates(), 0);
        }
        for (int i = 0; i < n; i++) {
            if (Double.doubleToLongBits(s.getX(i)) != Double.doubleToLongBits(t.getX(i))
                    || Double.doubleToLongBits(s.getY(i)) != Double.doubleToLongBits(t.getY(i))) {
                return false;
            }
        }
        return true;
    }

    /** The sequence's x, y against packed x, y from {@code from} (as many vertices as the sequence has). */
    private static boolean same(CoordinateSequence s, double[] xy, int from) {
        if (s instanceof CoordinateArraySequence) {
            // the usual hit, a fetched ring of coordinate objects: its own array (not a copy), plain loads
            Coordinate[] c = s.toCoordinateArray();
            for (int i = 0; i < c.length; i++) {
                if (Double.doubleToLongBits(c[i].x) != Double.doubleToLongBits(xy[from + 2 * i])
                        || Double.doubleToLongBits(c[i].y) != Double.doubleToLongBits(xy[from + 2 * i + 1])) {
                    return false;
                }
            }
            return true;
        }
        for (int i = 0; i < s.size(); i++) {
            if (Double.doubleToLongBits(s.getX(i)) != Double.doubleToLongBits(xy[from + 2 * i])
                    || Double.doubleToLongBits(s.getY(i)) != Double.doubleToLongBits(xy[from + 2 * i + 1])) {
                return false;
            }
        }
        return true;
    }

    /**
     * A copy with packed two-dimensional coordinates (16 bytes a vertex) and exactly the structure of g (also an
     * empty part of a MultiPolygon, which GeometryEditor would drop). Keys only hold polygons and multipolygons
     * ({@link FeatureMorpher} plans nothing else); any other type is copied as it is.
     */
    static Geometry copy2d(Geometry g) {
        if (g instanceof Polygon p) {
            LinearRing[] holes = new LinearRing[p.getNumInteriorRing()];
            for (int i = 0; i < holes.length; i++) {
                holes[i] = PACKED.createLinearRing(packed(ring(p, i)));
            }
            return PACKED.createPolygon(PACKED.createLinearRing(packed(ring(p, -1))), holes);
        }
        if (g instanceof MultiPolygon m) {
            Polygon[] parts = new Polygon[m.getNumGeometries()];
            for (int i = 0; i < parts.length; i++) {
                parts[i] = (Polygon) copy2d(m.getGeometryN(i));
            }
            return PACKED.createMultiPolygon(parts);
        }
        return g.copy();
    }

    private static CoordinateSequence packed(CoordinateSequence s) {
        double[] xy = new double[2 * s.size()];
        for (int i = 0; i < s.size(); i++) {
            xy[2 * i] = s.getX(i);
            xy[2 * i + 1] = s.getY(i);
        }
        return new PackedCoordinateSequence.Double(xy, 2, 0);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PlanKey k && k.hash == hash && k.context.equals(context) && sameGeometries(k);
    }

    /** Whether both keys hold the same two geometries, whatever their forms (package-private for the test). */
    boolean sameGeometries(PlanKey k) {
        if (xy != null && k.xy != null) {
            // Arrays.equals compares doubles as doubleToLongBits does: -0.0 is not 0.0, NaN is NaN
            return Arrays.equals(shape, k.shape) && Arrays.equals(xy, k.xy);
        }
        if (k.xy != null) {
            return k.matches(detailed, generalized); // the usual hit: a lookup against a stored key
        }
        if (xy != null) {
            return matches(k.detailed, k.generalized);
        }
        return same(k.detailed, detailed) && same(k.generalized, generalized);
    }

    @Override
    public int hashCode() {
        return hash;
    }

    @Override
    public String toString() {
        int vertices = xy != null ? xy.length / 2 : detailed.getNumPoints() + generalized.getNumPoints();
        return "PlanKey[" + vertices + " vertices, " + context + "]";
    }
}
