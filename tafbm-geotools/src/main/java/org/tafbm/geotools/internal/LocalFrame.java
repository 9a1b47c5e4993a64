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
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import si.uom.NonSI;

/**
 * The frame a footprint is morphed in. Turning angles are only meaningful where angles are preserved, so:
 *
 * <ul>
 *   <li>data in a projected CRS (or without a CRS) is morphed as it is: the frame is the identity;</li>
 *   <li>data in a geographic CRS (for example EPSG:4326, longitude and latitude in degrees, in either axis order)
 *       is projected, per feature, into a local east/north frame in metres centred on the feature, morphed
 *       there, and projected back. The local frame is the equirectangular projection with the ellipsoid's
 *       meridional radius M(φ0) and prime-vertical radius N(φ0) at the centre latitude φ0:
 *       x = N(φ0)·cos φ0·(λ − λ0), y = M(φ0)·(φ − φ0). It is exact (scale 1 in every direction, hence
 *       conformal) at the centre; across a footprint of extent d the scale varies by about (d / R)·tan φ0,
 *       e.g. 3·10⁻⁵ for 100 m at 60° N, so an angle changes by well under 0.01°. The inverse is exact.</li>
 * </ul>
 *
 * <p>Longitude differences are wrapped to (−180°, 180°], so a footprint crossing the antimeridian stays whole in
 * the local frame (its result may then have longitudes beyond ±180°). Near the poles (|φ0| &gt; 89°) the frame
 * is not meaningful; such data should be kept in a polar projection. Immutable. Not API.
 */
public final class LocalFrame {
    private static final LocalFrame IDENTITY = new LocalFrame(null, 0, 0, 1, 1);

    /** How one layer's coordinates reach a local metric frame: the identity, or a geographic CRS's ellipsoid. */
    public static final class Factory {
        private static final Factory PROJECTED = new Factory(false, 0, 0, 0, 1, 1, "projected");

        private final boolean geographic;
        private final double semiMajor;
        private final double e2;
        private final int lonIndex;
        private final double lonToDeg;
        private final double latToDeg;
        private final String id;

        private Factory(boolean geographic, double semiMajor, double e2, int lonIndex, double lonToDeg,
                double latToDeg, String id) {
            this.geographic = geographic;
            this.semiMajor = semiMajor;
            this.e2 = e2;
            this.lonIndex = lonIndex;
            this.lonToDeg = lonToDeg;
            this.latToDeg = latToDeg;
            this.id = id;
        }

        /** The identity frame (projected data, or data of unknown CRS). */
        public static Factory projected() {
            return PROJECTED;
        }

        /**
         * The frame for data in the given CRS: geographic when its horizontal part is a {@link GeographicCRS},
         * the identity otherwise (including {@code null}).
         *
         * @throws IllegalArgumentException for a geographic CRS whose axes are not angles or whose axis order
         *     cannot be told (then the data cannot be morphed correctly, and the caller should say so)
         */
        public static Factory forCrs(CoordinateReferenceSystem crs) {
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
            double e2 = 1.0 - (b * b) / (a * a);
            String id = "geographic:" + a + ":" + b + ":" + lonIndex + ":" + lonToDeg + ":" + latToDeg;
            return new Factory(true, a, e2, lonIndex, lonToDeg, latToDeg, id);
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

        /** The local frame for a footprint with the given envelope (its centre is the frame's origin). */
        public LocalFrame around(Envelope env) {
            if (!geographic) {
                return IDENTITY;
            }
            double lon0 = env.centre().getOrdinate(lonIndex) * lonToDeg;
            double lat0 = env.centre().getOrdinate(1 - lonIndex) * latToDeg;
            double phi = Math.toRadians(lat0);
            double s = Math.sin(phi);
            double w = Math.sqrt(1.0 - e2 * s * s);
            double n = semiMajor / w; // prime vertical radius of curvature
            double m = semiMajor * (1.0 - e2) / (w * w * w); // meridional radius of curvature
            double kx = n * Math.cos(phi) * Math.PI / 180.0 * lonToDeg; // metres per unit of longitude
            double ky = m * Math.PI / 180.0 * latToDeg; // metres per unit of latitude
            return new LocalFrame(this, lon0 / lonToDeg, lat0 / latToDeg, kx, ky);
        }
    }

    private final Factory factory;
    private final double lon0;
    private final double lat0;
    private final double kx;
    private final double ky;

    private LocalFrame(Factory factory, double lon0, double lat0, double kx, double ky) {
        this.factory = factory;
        this.lon0 = lon0;
        this.lat0 = lat0;
        this.kx = kx;
        this.ky = ky;
    }

    /** True for the identity frame (projected data). */
    public boolean isIdentity() {
        return factory == null;
    }

    /** Metres per map unit of latitude in this frame (1 for the identity), to convert a distance option. */
    public double metresPerMapUnit() {
        return ky;
    }

    /** The geometry in the local metric frame: a new geometry, or the same one for the identity frame. */
    public Geometry project(Geometry g) {
        if (factory == null || g == null) {
            return g;
        }
        int li = factory.lonIndex;
        double period = 360.0 / factory.lonToDeg;
        return transformed(g, (u0, u1, out) -> {
            double lon = li == 0 ? u0 : u1;
            double lat = li == 0 ? u1 : u0;
            double d = lon - lon0;
            if (d > period / 2) {
                d -= period;
            } else if (d <= -period / 2) {
                d += period;
            }
            out[0] = d * kx;
            out[1] = (lat - lat0) * ky;
        });
    }

    /** The inverse of {@link #project(Geometry)}: a geometry of the local frame back in the layer's CRS. */
    public Geometry unproject(Geometry g) {
        if (factory == null || g == null) {
            return g;
        }
        int li = factory.lonIndex;
        return transformed(g, (x, y, out) -> {
            double lon = lon0 + x / kx;
            double lat = lat0 + y / ky;
            out[li] = lon;
            out[1 - li] = lat;
        });
    }

    @Override
    public String toString() {
        return factory == null ? "LocalFrame[identity]"
                : "LocalFrame[" + factory.id + " at " + lon0 + ", " + lat0 + "]";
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
