package org.tafbm.geotools.internal;

import javax.measure.IncommensurableException;
import javax.measure.Unit;
import javax.measure.UnitConverter;
import org.geotools.api.referencing.crs.CoordinateReferenceSystem;
import org.geotools.api.referencing.crs.GeographicCRS;
import org.geotools.api.referencing.crs.SingleCRS;
import org.geotools.api.referencing.cs.CoordinateSystem;
import org.geotools.api.referencing.datum.Ellipsoid;
import org.geotools.referencing.CRS;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.frame.LocalFrame;
import si.uom.NonSI;

/**
 * The frame a layer's footprints are morphed in, read from its CRS. Turning angles are only meaningful where
 * angles are preserved, so:
 *
 * <ul>
 *   <li>data in a projected CRS (or without a CRS) is morphed as it is: the frame is the identity;</li>
 *   <li>data in a geographic CRS (for example EPSG:4326, longitude and latitude in degrees, in either axis order)
 *       is projected, per feature, into the core's {@link LocalFrame} on the CRS's ellipsoid, centred on the
 *       feature, morphed there, and projected back. That class holds the math and states its accuracy and
 *       limits (exact at the centre; about 3·10⁻⁵ scale variation for 100 m at 60° N; origins beyond
 *       ±{@value LocalFrame#MAX_LATITUDE}° latitude are refused).</li>
 * </ul>
 *
 * <p>What this class adds is GeoTools: telling a geographic CRS, the axis order (latitude first or longitude
 * first), the axes' angular units (converted to degrees on the way in and back on the way out) and the
 * ellipsoid. Longitude differences are wrapped to (−180°, 180°], so a footprint crossing the antimeridian stays
 * whole in the local frame; its result is not wrapped back and may have longitudes beyond ±180°, which keeps it
 * whole for the renderer. Immutable. Not API.
 */
public final class FrameFactory {
    private static final FrameFactory PROJECTED = new FrameFactory(false, 0, 0, 0, 1, 1, "projected");
    private static final Frame IDENTITY = new Frame(null, null);

    private final boolean geographic;
    private final double semiMajor;
    private final double semiMinor;
    private final int lonIndex;
    private final double lonToDeg;
    private final double latToDeg;
    private final String id;

    private FrameFactory(boolean geographic, double semiMajor, double semiMinor, int lonIndex, double lonToDeg,
            double latToDeg, String id) {
        this.geographic = geographic;
        this.semiMajor = semiMajor;
        this.semiMinor = semiMinor;
        this.lonIndex = lonIndex;
        this.lonToDeg = lonToDeg;
        this.latToDeg = latToDeg;
        this.id = id;
    }

    /** The identity frame (projected data, or data of unknown CRS). */
    public static FrameFactory projected() {
        return PROJECTED;
    }

    /**
     * The frame for data in the given CRS: geographic when its horizontal part is a {@link GeographicCRS}, the
     * identity otherwise (including {@code null}).
     *
     * @throws IllegalArgumentException for a geographic CRS whose axes are not angles or whose axis order
     *     cannot be told (then the data cannot be morphed correctly, and the caller should say so)
     */
    public static FrameFactory forCrs(CoordinateReferenceSystem crs) {
        if (crs == null) {
            return PROJECTED;
        }
        SingleCRS horizontal = CRS.getHorizontalCRS(crs);
        if (!(horizontal instanceof GeographicCRS geo)) {
            return PROJECTED;
        }
        // CRS.getAxisOrder tells EPSG:4326 as NORTH_EAST unless longitude-first is forced (GeoServer forces
        // it by default): both occur, so read it from the CRS rather than assume
        CRS.AxisOrder order = CRS.getAxisOrder(geo);
        int lonIndex;
        if (order == CRS.AxisOrder.EAST_NORTH) {
            lonIndex = 0;
        } else if (order == CRS.AxisOrder.NORTH_EAST) {
            lonIndex = 1;
        } else {
            throw new IllegalArgumentException("Cannot tell the axis order of the geographic CRS "
                    + geo.getName() + "; tafbm:Morph needs longitude and latitude axes");
        }
        CoordinateSystem cs = geo.getCoordinateSystem();
        double lonToDeg = toDegrees(cs.getAxis(lonIndex).getUnit(), geo);
        double latToDeg = toDegrees(cs.getAxis(1 - lonIndex).getUnit(), geo);
        Ellipsoid ellipsoid = geo.getDatum().getEllipsoid();
        double a = ellipsoid.getSemiMajorAxis();
        double b = ellipsoid.getSemiMinorAxis();
        String id = "geographic:" + a + ":" + b + ":" + lonIndex + ":" + lonToDeg + ":" + latToDeg;
        return new FrameFactory(true, a, b, lonIndex, lonToDeg, latToDeg, id);
    }

    private static double toDegrees(Unit<?> unit, GeographicCRS crs) {
        if (unit == null) {
            return 1.0;
        }
        try {
            UnitConverter c = unit.getConverterToAny(NonSI.DEGREE_ANGLE);
            return c.convert(1.0) - c.convert(0.0);
        } catch (IncommensurableException | RuntimeException e) {
            throw new IllegalArgumentException("The geographic CRS " + crs.getName() + " has an axis in "
                    + unit + ", not an angle; tafbm:Morph cannot place it in a local metric frame", e);
        }
    }

    public boolean isGeographic() {
        return geographic;
    }

    /** Names the frame in cache keys. */
    public String id() {
        return id;
    }

    /**
     * The frame for a footprint with the given envelope (its centre is the frame's origin).
     *
     * @throws IllegalArgumentException for geographic data whose centre is not finite or is within half a
     *     degree of a pole (see {@link LocalFrame})
     */
    public Frame around(Envelope env) {
        if (!geographic) {
            return IDENTITY;
        }
        Coordinate c = env.centre();
        if (c == null) {
            throw new IllegalArgumentException("A local frame about an empty envelope has no origin");
        }
        double lon0 = c.getOrdinate(lonIndex) * lonToDeg;
        double lat0 = c.getOrdinate(1 - lonIndex) * latToDeg;
        return new Frame(this, LocalFrame.about(lon0, lat0, semiMajor, semiMinor));
    }

    /** One footprint's frame: the identity, or a core {@link LocalFrame} read through the layer's axes. */
    public static final class Frame {
        private final FrameFactory factory;
        private final LocalFrame local;

        private Frame(FrameFactory factory, LocalFrame local) {
            this.factory = factory;
            this.local = local;
        }

        /** True for the identity frame (projected data). */
        public boolean isIdentity() {
            return local == null;
        }

        /** Metres per map unit of latitude in this frame (1 for the identity), to convert a distance option. */
        public double metresPerMapUnit() {
            return local == null ? 1.0 : local.metresPerDegreeLatitude() * factory.latToDeg;
        }

        /** The geometry in the local metric frame: a new geometry, or the same one for the identity frame. */
        public Geometry project(Geometry g) {
            if (local == null || g == null) {
                return g;
            }
            int li = factory.lonIndex;
            double lonToDeg = factory.lonToDeg;
            double latToDeg = factory.latToDeg;
            return transformed(g, (u0, u1, out) -> {
                double lon = li == 0 ? u0 : u1;
                double lat = li == 0 ? u1 : u0;
                out[0] = local.easting(lon * lonToDeg);
                out[1] = local.northing(lat * latToDeg);
            });
        }

        /** The inverse of {@link #project(Geometry)}: a geometry of the local frame back in the layer's CRS. */
        public Geometry unproject(Geometry g) {
            if (local == null || g == null) {
                return g;
            }
            int li = factory.lonIndex;
            double lonToDeg = factory.lonToDeg;
            double latToDeg = factory.latToDeg;
            return transformed(g, (x, y, out) -> {
                // LocalFrame.longitude is not wrapped back to ±180°: the footprint stays whole
                out[li] = local.longitude(x) / lonToDeg;
                out[1 - li] = local.latitude(y) / latToDeg;
            });
        }

        @Override
        public String toString() {
            return local == null ? "Frame[identity]" : "Frame[" + factory.id + " " + local + "]";
        }
    }

    private interface PointMap {
        void map(double u0, double u1, double[] out);
    }

    private static Geometry transformed(Geometry g, PointMap f) {
        Geometry copy = g.copy();
        double[] out = new double[2];
        copy.apply(new CoordinateSequenceFilter() {
            @Override
            public void filter(CoordinateSequence seq, int i) {
                f.map(seq.getOrdinate(i, 0), seq.getOrdinate(i, 1), out);
                seq.setOrdinate(i, 0, out[0]);
                seq.setOrdinate(i, 1, out[1]);
            }

            @Override
            public boolean isDone() {
                return false;
            }

            @Override
            public boolean isGeometryChanged() {
                return true;
            }
        });
        copy.geometryChanged();
        return copy;
    }
}
