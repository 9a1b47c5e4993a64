package org.tafbm.geotools.internal;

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
 * <p>The hash is a cheap polynomial over the structure, each ring's size and the bits of a few of its
 * coordinates (four at most, evenly spaced), computed once; {@link #equals} then compares
 * both geometries in full (the same class at every level, the same number of parts, rings and coordinates, and
 * every x and y bit for bit, as {@link Double#doubleToLongBits} gives them, so -0.0 differs from 0.0 and NaN
 * equals NaN), so a hash collision never hands out another building's plan. z and m are not part of the key:
 * plans are two-dimensional. The SRID is not either: the frame, which the context names, stands for the CRS.
 *
 * <p>A key made for a lookup ({@link #PlanKey}) holds the caller's geometries, no copy and no serialization;
 * {@link #detached()} makes the key that is stored, holding compact two-dimensional copies, so that nothing done
 * later to a drawn or fetched geometry can change a cached key. Immutable once detached. Not API.
 */
public final class PlanKey {
    private static final GeometryFactory PACKED = new GeometryFactory(PackedCoordinateSequenceFactory.DOUBLE_FACTORY);
    /** The most vertices of a ring that enter the hash. */
    private static final int HASHED_VERTICES = 4;

    private final Geometry detailed;
    private final Geometry generalized;
    private final String context;
    private final int hash;

    /** A lookup key over the caller's geometries (not copied: do not change them while the key is in use). */
    public PlanKey(Geometry detailed, Geometry generalized, String context) {
        this(detailed, generalized, context, hash(Objects.requireNonNull(detailed, "detailed"),
                Objects.requireNonNull(generalized, "generalized"), Objects.requireNonNull(context, "context")));
    }

    private PlanKey(Geometry detailed, Geometry generalized, String context, int hash) {
        this.detailed = detailed;
        this.generalized = generalized;
        this.context = context;
        this.hash = hash;
    }

    /** The same key holding two-dimensional copies of its geometries (what the cache stores). */
    public PlanKey detached() {
        return new PlanKey(copy2d(detailed), copy2d(generalized), context, hash);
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
     * The ring's size and at most {@value #HASHED_VERTICES} of its vertices, evenly spaced: enough to tell
     * buildings apart (two footprints rarely share a vertex, let alone four), and a constant cost per ring.
     * Footprints that differ only in other vertices (an edited building and its old shape) share the hash,
     * and {@link #equals} tells them apart.
     */
    private static int hash(CoordinateSequence s) {
        int n = s.size();
        int h = n;
        int k = Math.min(n, HASHED_VERTICES);
        for (int j = 0; j < k; j++) {
            int i = j * n / k;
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
        // the usual hit: a fetched ring (coordinate objects) against a stored one (packed x, y): plain loads
        if (t instanceof PackedCoordinateSequence.Double p && p.getDimension() == 2
                && s instanceof CoordinateArraySequence) {
            return same(s.toCoordinateArray(), p.getRawCoordinates());
        }
        if (s instanceof PackedCoordinateSequence.Double p && p.getDimension() == 2
                && t instanceof CoordinateArraySequence) {
            return same(t.toCoordinateArray(), p.getRawCoordinates());
        }
        for (int i = 0; i < n; i++) {
            if (Double.doubleToLongBits(s.getX(i)) != Double.doubleToLongBits(t.getX(i))
                    || Double.doubleToLongBits(s.getY(i)) != Double.doubleToLongBits(t.getY(i))) {
                return false;
            }
        }
        return true;
    }

    /** Coordinates (the sequence's own array, not copied) against packed x, y of the same length. */
    private static boolean same(Coordinate[] c, double[] xy) {
        for (int i = 0; i < c.length; i++) {
            if (Double.doubleToLongBits(c[i].x) != Double.doubleToLongBits(xy[2 * i])
                    || Double.doubleToLongBits(c[i].y) != Double.doubleToLongBits(xy[2 * i + 1])) {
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
        return o instanceof PlanKey k && k.hash == hash && k.context.equals(context) && same(k.detailed, detailed)
                && same(k.generalized, generalized);
    }

    @Override
    public int hashCode() {
        return hash;
    }

    @Override
    public String toString() {
        return "PlanKey[" + detailed.getNumPoints() + "+" + generalized.getNumPoints() + " vertices, " + context + "]";
    }
}
