package org.tafbm.geotools.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;

/**
 * The cache key of one map feature's plan: its relation, the detailed geometries in their canonical order, the
 * generalized geometry, the marker angle and a context string (options, strategy, frame). The hash is taken
 * from the structure and a few coordinates of each ring; {@link #equals} compares every geometry exactly
 * ({@link Geometry#equalsExact(Geometry)}: type, structure and each coordinate), so a hash collision never hands
 * out another building's plan.
 *
 * <p>A key made for a lookup holds the caller's geometries (no copy); {@link #detached()} makes the copy that is
 * stored, so that nothing the renderer later does to a drawn geometry can change a cached key. Not API.
 */
public final class MapPlanKey {
    /** The most vertices of a sequence that enter the hash. */
    private static final int HASHED_VERTICES = 4;

    private final String relation;
    private final List<Geometry> detailed;
    private final Geometry generalized;
    private final double azimuth;
    private final String context;
    private final int hash;

    /** @param generalized may be null (1:0) */
    public MapPlanKey(String relation, List<Geometry> detailed, Geometry generalized, double azimuth,
            String context) {
        this(relation, List.copyOf(detailed), generalized, azimuth, context, 0);
    }

    private MapPlanKey(String relation, List<Geometry> detailed, Geometry generalized, double azimuth,
            String context, int unused) {
        this.relation = Objects.requireNonNull(relation, "relation");
        this.detailed = detailed;
        this.generalized = generalized;
        this.azimuth = azimuth;
        this.context = Objects.requireNonNull(context, "context");
        int h = relation.hashCode();
        for (Geometry g : detailed) {
            h = 31 * h + hash(g);
        }
        h = 31 * h + (generalized == null ? 0 : hash(generalized));
        h = 31 * h + Double.hashCode(azimuth);
        this.hash = 31 * h + context.hashCode();
    }

    /** The same key holding copies of its geometries (what the cache stores). */
    public MapPlanKey detached() {
        List<Geometry> copies = new ArrayList<>(detailed.size());
        for (Geometry g : detailed) {
            copies.add(g.copy());
        }
        return new MapPlanKey(relation, List.copyOf(copies), generalized == null ? null : generalized.copy(),
                azimuth, context, 0);
    }

    /**
     * The hash of g's type and structure and of at most {@value #HASHED_VERTICES} coordinates of each of its
     * sequences, evenly spaced (as {@link PlanKey}'s): a constant cost per ring, where reading every vertex twice
     * (here and in {@link #equals}) cost as much again as the comparison. Geometries that
     * {@link Geometry#equalsExact(Geometry)} finds equal have the same structure and coordinates, so the same hash.
     */
    private static int hash(Geometry g) {
        int h = g.getGeometryType().hashCode();
        if (g instanceof Polygon p) {
            h = 31 * h + hash(p.getExteriorRing().getCoordinateSequence());
            for (int i = 0; i < p.getNumInteriorRing(); i++) {
                h = 31 * h + hash(p.getInteriorRingN(i).getCoordinateSequence());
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

    private static int hash(CoordinateSequence s) {
        int n = s.size();
        int h = n;
        int k = Math.min(n, HASHED_VERTICES);
        for (int j = 0; j < k; j++) {
            int i = j * n / k;
            // + 0.0 makes -0.0 hash as 0.0, which equalsExact takes as equal
            h = 31 * (31 * h + Double.hashCode(s.getX(i) + 0.0)) + Double.hashCode(s.getY(i) + 0.0);
        }
        return h;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof MapPlanKey k) || k.hash != hash || !k.relation.equals(relation)
                || k.detailed.size() != detailed.size() || Double.compare(k.azimuth, azimuth) != 0
                || !k.context.equals(context) || (k.generalized == null) != (generalized == null)) {
            return false;
        }
        for (int i = 0; i < detailed.size(); i++) {
            if (!k.detailed.get(i).equalsExact(detailed.get(i))) {
                return false;
            }
        }
        return generalized == null || k.generalized.equalsExact(generalized);
    }

    @Override
    public int hashCode() {
        return hash;
    }

    @Override
    public String toString() {
        return "MapPlanKey[" + relation + ", " + detailed.size() + " detailed, " + context + "]";
    }
}
