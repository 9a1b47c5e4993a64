package org.tafbm.geotools.internal;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFactory;
import org.locationtech.jts.geom.CoordinateXY;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.impl.CoordinateArraySequence;
import org.locationtech.jts.geom.impl.CoordinateArraySequenceFactory;
import org.locationtech.jts.geom.impl.PackedCoordinateSequence;
import org.locationtech.jts.geom.impl.PackedCoordinateSequenceFactory;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;

/** The pair-plan cache key: a cheap hash, and on a hash match a full comparison of both geometries. */
class PlanKeyTest {
    private static final GeometryFactory GF = new GeometryFactory();
    /** How fetched geometries may hold coordinates: objects, objects without z, packed x y, packed x y z. */
    private static final List<CoordinateSequenceFactory> STORAGES = List.of(CoordinateArraySequenceFactory.instance(),
            new TwoDimensional(false), new TwoDimensional(true), PackedCoordinateSequenceFactory.DOUBLE_FACTORY);
    // an L-shaped footprint in EPSG:3067 metres, and its rectangle
    private static final Polygon A = poly("POLYGON ((385100.5 6672100.25, 385130.75 6672100.25, 385130.75 6672112.5,"
            + " 385112.5 6672112.5, 385112.5 6672125, 385100.5 6672125, 385100.5 6672100.25))");
    private static final Polygon B = poly("POLYGON ((385100 6672100, 385131 6672100, 385131 6672125,"
            + " 385100 6672125, 385100 6672100))");

    private static Polygon poly(String wkt) {
        try {
            return (Polygon) new WKTReader(GF).read(wkt);
        } catch (ParseException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * A with vertex 1's x changed in mantissa bits 0 and 32 at once: Double.hashCode (the low word xor the high
     * word) is the same, the coordinate is 2^32 ulps (0.25 m here) away.
     */
    private static Polygon collidingWithA() {
        Coordinate[] c = A.getCoordinates();
        long bits = Double.doubleToLongBits(c[1].x) ^ (1L << 32 | 1L);
        c[1] = new Coordinate(Double.longBitsToDouble(bits), c[1].y);
        return GF.createPolygon(c);
    }

    @Test
    void twoDifferentFootprintsForcedToCollideAreDifferentKeys() {
        Polygon a2 = collidingWithA();
        double moved = a2.getExteriorRing().getCoordinateN(1).x - A.getExteriorRing().getCoordinateN(1).x;
        assertThat(Math.abs(moved)).isCloseTo(0.25, org.assertj.core.data.Offset.offset(1e-9)); // + 2^-34
        assertThat(a2.isValid()).isTrue();
        // the collision is real: the same hash for both geometries, so the same key hash
        assertThat(PlanKey.hash(a2)).isEqualTo(PlanKey.hash(A));
        PlanKey k = new PlanKey(A, B, "ctx");
        PlanKey k2 = new PlanKey(a2, B, "ctx");
        assertThat(k2.hashCode()).isEqualTo(k.hashCode());
        assertThat(k2).isNotEqualTo(k);
        assertThat(k2).isNotEqualTo(k.detached());
        assertThat(k.detached()).isNotEqualTo(k2.detached());

        // in the cache: one plan for A; a lookup for a2 misses instead of taking A's
        BoundedCache<PlanKey, String> cache = new BoundedCache<>(16);
        cache.putIfAbsent(k.detached(), "plan of A");
        assertThat(cache.getIfPresent(k2)).isNull();
        assertThat(cache.getIfPresent(new PlanKey(A.copy(), B.copy(), "ctx"))).isEqualTo("plan of A");
        cache.putIfAbsent(k2.detached(), "plan of a2");
        assertThat(cache.getIfPresent(k2)).isEqualTo("plan of a2");
        assertThat(cache.getIfPresent(k)).isEqualTo("plan of A");
        assertThat(cache.size()).isEqualTo(2);
    }

    @Test
    void footprintsDifferingOnlyInAVertexTheHashSkipsAreDifferentKeys() {
        // A has 7 coordinates; the hash reads 2 of them (0, 1): move vertex 2 by 0.5 m
        Coordinate[] c = A.getCoordinates();
        c[2] = new Coordinate(c[2].x, c[2].y - 0.5);
        Polygon moved = GF.createPolygon(c);
        assertThat(PlanKey.hash(moved)).isEqualTo(PlanKey.hash(A));
        PlanKey k = new PlanKey(A, B, "ctx");
        PlanKey k2 = new PlanKey(moved, B, "ctx");
        assertThat(k2.hashCode()).isEqualTo(k.hashCode());
        assertThat(k2).isNotEqualTo(k).isNotEqualTo(k.detached());
        BoundedCache<PlanKey, String> cache = new BoundedCache<>(16);
        cache.putIfAbsent(k.detached(), "plan of A");
        assertThat(cache.getIfPresent(k2)).isNull();
        cache.putIfAbsent(k2.detached(), "plan of the edited A");
        assertThat(cache.getIfPresent(new PlanKey(moved.copy(), B, "ctx"))).isEqualTo("plan of the edited A");
        assertThat(cache.getIfPresent(new PlanKey(A.copy(), B, "ctx"))).isEqualTo("plan of A");
    }

    @Test
    void everyOrdinateOfEveryVertexIsComparedInEveryCoordinateStorage() {
        Polygon withHole = poly("POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0), (10 10, 10 20, 20 20, 20 10, 10 10))");
        PlanKey stored = new PlanKey(A, withHole, "ctx").detached();
        for (CoordinateSequenceFactory storage : STORAGES) {
            GeometryFactory f = new GeometryFactory(storage);
            Polygon a = (Polygon) f.createGeometry(A);
            Polygon b = (Polygon) f.createGeometry(withHole);
            PlanKey same = new PlanKey(a, b, "ctx");
            assertThat(same).as("%s", storage).isEqualTo(stored).hasSameHashCodeAs(stored);
            assertThat(stored).as("%s", storage).isEqualTo(same);
            for (int ring = -1; ring < 1; ring++) {
                int n = (ring < 0 ? b.getExteriorRing() : b.getInteriorRingN(ring)).getNumPoints();
                for (int i = 0; i < n; i++) {
                    for (int ordinate = 0; ordinate < 2; ordinate++) {
                        Polygon changed = (Polygon) b.copy();
                        CoordinateSequence s = (ring < 0 ? changed.getExteriorRing()
                                : changed.getInteriorRingN(ring)).getCoordinateSequence();
                        s.setOrdinate(i, ordinate, Math.nextUp(s.getOrdinate(i, ordinate)));
                        changed.geometryChanged();
                        PlanKey k = new PlanKey(a, changed, "ctx");
                        assertThat(k).as("%s ring %d vertex %d ordinate %d", storage, ring, i, ordinate)
                                .isNotEqualTo(stored);
                        assertThat(stored).isNotEqualTo(k);
                    }
                }
            }
            // -0.0 and 0.0 are told apart on every path, as in the generic comparison
            Polygon negativeZero = (Polygon) b.copy();
            negativeZero.getExteriorRing().getCoordinateSequence().setOrdinate(1, 1, -0.0);
            negativeZero.geometryChanged();
            assertThat(new PlanKey(a, negativeZero, "ctx")).as("%s", storage).isNotEqualTo(stored);
        }
    }

    @Test
    void theKeyIsTheContentOfBothGeometriesAndTheContext() {
        PlanKey k = new PlanKey(A, B, "ctx");
        assertThat(new PlanKey(A.copy(), B.copy(), "ctx")).isEqualTo(k).hasSameHashCodeAs(k);
        assertThat(new PlanKey(B, A, "ctx")).isNotEqualTo(k);
        assertThat(new PlanKey(A, B, "other options")).isNotEqualTo(k);
        // a one-part MultiPolygon is another type (its plan's output is typed after it)
        assertThat(new PlanKey(GF.createMultiPolygon(new Polygon[] {A}), B, "ctx")).isNotEqualTo(k);
        // bit for bit, as the WKB key compared: -0.0 is not 0.0, NaN is NaN
        Polygon zero = poly("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Coordinate[] c = zero.getCoordinates();
        c[1] = new Coordinate(10, -0.0);
        Polygon negativeZero = GF.createPolygon(c);
        assertThat(new PlanKey(negativeZero, B, "ctx")).isNotEqualTo(new PlanKey(zero, B, "ctx"));
        c[2] = new Coordinate(Double.NaN, 10);
        Polygon nan = GF.createPolygon(GF.createLinearRing(c.clone()));
        Polygon nan2 = GF.createPolygon(GF.createLinearRing(c.clone()));
        assertThat(new PlanKey(nan, B, "ctx")).isEqualTo(new PlanKey(nan2, B, "ctx"));
        // z is not part of the key (plans are two-dimensional)
        Coordinate[] z = A.getCoordinates();
        for (int i = 0; i < z.length; i++) {
            z[i] = new Coordinate(z[i].x, z[i].y, 12.5);
        }
        assertThat(new PlanKey(GF.createPolygon(z), B, "ctx")).isEqualTo(k);
    }

    @Test
    void theStoredKeyIsACopyThatLaterChangesToTheInputCannotReach() {
        Polygon a = (Polygon) A.copy();
        Polygon withHole = poly("POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0), (10 10, 10 20, 20 20, 20 10, 10 10))");
        PlanKey stored = new PlanKey(a, withHole, "ctx").detached();
        assertThat(stored).isEqualTo(new PlanKey(A, withHole, "ctx"));
        Geometry copy = PlanKey.copy2d(withHole);
        assertThat(copy.equalsExact(withHole)).isTrue();
        assertThat(((Polygon) copy).getNumInteriorRing()).isEqualTo(1);
        // the renderer (or anything) changes the geometry it was given: the stored key does not follow
        a.getExteriorRing().getCoordinateSequence().setOrdinate(1, 0, 0.0);
        a.geometryChanged();
        assertThat(stored).isEqualTo(new PlanKey(A, withHole, "ctx"));
        assertThat(stored).isNotEqualTo(new PlanKey(a, withHole, "ctx"));
    }

    /**
     * The stored key of a polygonal pair is two flat arrays (structure, coordinates): it must tell apart exactly
     * what the geometries themselves told apart. Every key of a catalogue against every other, in each of the
     * three pairings of forms (lookup against stored, stored against lookup, stored against stored), agrees with
     * the geometry comparison of the lookups, including pairs whose coordinates are the same sequence in another
     * structure (the parts split differently between a and b, a ring moved from a's holes into another part).
     */
    @Test
    void flatStoredKeysTellApartWhatTheGeometriesTellApart() {
        Polygon p1 = poly("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Polygon p2 = poly("POLYGON ((20 0, 30 0, 30 10, 20 10, 20 0))");
        Polygon p3 = poly("POLYGON ((40 0, 50 0, 50 10, 40 10, 40 0))");
        Polygon withHole = poly("POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0), (10 10, 10 20, 20 20, 20 10, 10 10))");
        Polygon shellOnly = poly("POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0))");
        Polygon holeAsShell = poly("POLYGON ((10 10, 10 20, 20 20, 20 10, 10 10))");
        GeometryFactory packed = new GeometryFactory(new TwoDimensional(true));
        Geometry[][] pairs = {
            {A, B},
            {packed.createGeometry(A), packed.createGeometry(B)}, // the same content in another storage
            {B, A},
            {GF.createMultiPolygon(new Polygon[] {A}), B},
            {A, withHole},
            {A, GF.createMultiPolygon(new Polygon[] {shellOnly, holeAsShell})}, // withHole's rings as two parts
            {GF.createMultiPolygon(new Polygon[] {p1, p2}), GF.createMultiPolygon(new Polygon[] {p3})},
            {GF.createMultiPolygon(new Polygon[] {p1}), GF.createMultiPolygon(new Polygon[] {p2, p3})},
            {GF.createMultiPolygon(new Polygon[] {p1, p2, p3}), GF.createMultiPolygon(new Polygon[0])},
            {GF.createMultiPolygon(new Polygon[] {p1, GF.createPolygon()}), p2}, // an empty part is kept
            {GF.createMultiPolygon(new Polygon[] {p1}), p2},
            {collidingWithA(), B},
        };
        int equalPairs = 0;
        for (int i = 0; i < pairs.length; i++) {
            PlanKey lookupI = new PlanKey(pairs[i][0], pairs[i][1], "ctx");
            PlanKey storedI = lookupI.detached();
            for (int j = 0; j < pairs.length; j++) {
                PlanKey lookupJ = new PlanKey(pairs[j][0], pairs[j][1], "ctx");
                PlanKey storedJ = lookupJ.detached();
                boolean expected = PlanKey.same(pairs[i][0], pairs[j][0]) && PlanKey.same(pairs[i][1], pairs[j][1]);
                assertThat(lookupI.sameGeometries(storedJ)).as("lookup %d, stored %d", i, j).isEqualTo(expected);
                assertThat(storedI.sameGeometries(lookupJ)).as("stored %d, lookup %d", i, j).isEqualTo(expected);
                assertThat(storedI.sameGeometries(storedJ)).as("stored %d, stored %d", i, j).isEqualTo(expected);
                assertThat(storedI.equals(lookupJ)).isEqualTo(lookupI.equals(lookupJ));
                equalPairs += expected ? 1 : 0;
            }
        }
        // the diagonal and the two storages of (A, B) both ways: nothing else is equal
        assertThat(equalPairs).isEqualTo(pairs.length + 2);
    }

    @Test
    void aPairThatIsNotPolygonalIsStoredAsGeometryCopies() {
        Geometry line = GF.createLineString(A.getCoordinates());
        Polygon a = (Polygon) A.copy();
        PlanKey stored = new PlanKey(a, line, "ctx").detached();
        assertThat(stored).isEqualTo(new PlanKey(A, line.copy(), "ctx")).isNotEqualTo(new PlanKey(A, B, "ctx"));
        assertThat(stored.detached()).isEqualTo(stored);
        a.getExteriorRing().getCoordinateSequence().setOrdinate(1, 0, 0.0);
        a.geometryChanged();
        assertThat(stored).isEqualTo(new PlanKey(A, line, "ctx")).isNotEqualTo(new PlanKey(a, line, "ctx"));
        // a flat stored key is already a copy: detaching it again gives it back, and the cache keeps one entry
        PlanKey flat = new PlanKey(A, B, "ctx").detached();
        assertThat(flat.detached()).isSameAs(flat);
        BoundedCache<PlanKey, String> cache = new BoundedCache<>(16);
        assertThat(cache.putIfAbsent(flat, "plan")).isTrue();
        assertThat(cache.putIfAbsent(new PlanKey(A.copy(), B.copy(), "ctx").detached(), "again")).isFalse();
        assertThat(cache.size()).isEqualTo(1);
    }

    /** Two-dimensional coordinates: {@link CoordinateXY} objects, or packed x, y (as the stored key holds them). */
    private static final class TwoDimensional implements CoordinateSequenceFactory {
        private final boolean packed;

        TwoDimensional(boolean packed) {
            this.packed = packed;
        }

        @Override
        public CoordinateSequence create(Coordinate[] coordinates) {
            if (packed) {
                double[] xy = new double[2 * coordinates.length];
                for (int i = 0; i < coordinates.length; i++) {
                    xy[2 * i] = coordinates[i].x;
                    xy[2 * i + 1] = coordinates[i].y;
                }
                return new PackedCoordinateSequence.Double(xy, 2, 0);
            }
            Coordinate[] xy = new Coordinate[coordinates.length];
            for (int i = 0; i < xy.length; i++) {
                xy[i] = new CoordinateXY(coordinates[i].x, coordinates[i].y);
            }
            return new CoordinateArraySequence(xy, 2, 0);
        }

        @Override
        public CoordinateSequence create(CoordinateSequence coordSeq) {
            return create(coordSeq.toCoordinateArray());
        }

        @Override
        public CoordinateSequence create(int size, int dimension) {
            return create(new Coordinate[size]);
        }

        @Override
        public String toString() {
            return packed ? "packed x y" : "CoordinateXY";
        }
    }
}
