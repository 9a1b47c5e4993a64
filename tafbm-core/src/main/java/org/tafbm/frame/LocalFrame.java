package org.tafbm.frame;

import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Geometry;

/**
 * A local east/north frame in metres about an origin (λ0, φ0) given in degrees of longitude and latitude: the
 * equirectangular projection with the meridional radius of curvature M(φ0) and the prime-vertical radius
 * N(φ0) of an ellipsoid at the origin latitude,
 *
 * <pre>
 *     x = N(φ0)·cos φ0·(λ − λ0)·π/180,      y = M(φ0)·(φ − φ0)·π/180,
 * </pre>
 *
 * so that the morph, whose tolerances (the match radius r in particular) are lengths and whose turning angles
 * need a plane that keeps angles, can run on geographic data in metres, its result going back to degrees.
 *
 * <ul>
 *   <li>{@link #about(double, double)} and {@link #about(Geometry)} use the sphere of the mean Earth radius
 *       {@link #EARTH_RADIUS} (M = N = R); {@link #about(double, double, double, double)} takes the semi-axes of
 *       an ellipsoid (for example a CRS's datum; WGS 84 is 6,378,137 m and 6,356,752.314245 m).</li>
 *   <li>At the origin the frame is exact: scale 1 in every direction on its sphere or ellipsoid, hence
 *       conformal. At a distance d from the origin the east-west scale is off by about (d / R)·tan φ0 (for
 *       100 m: 1.6·10⁻⁵ at 45°, 2.7·10⁻⁵ at 60°, 1.6·10⁻⁴ at 84°), the north-south scale by far less; angles
 *       change by the same order in radians (2.7·10⁻⁵ rad ≈ 0.0015° for 100 m at 60°). For a building within
 *       1 km of the origin, up to 70° of latitude, that is below half a millimetre per metre; it grows with
 *       tan φ0 towards the poles.</li>
 *   <li>The sphere ignores the flattening: measured against WGS 84, its lengths are off by up to about 0.6 %
 *       and its corner angles by up to about 0.4° at the equator (0.1° at 60°), because M/N ≠ 1 on the
 *       ellipsoid. Use the ellipsoid factory where the datum is known and that matters.</li>
 *   <li>Poles: an origin with |φ0| &gt; {@value #MAX_LATITUDE}° is refused ({@link IllegalArgumentException}),
 *       as is a non-finite one: cos φ0 → 0 there and the frame is meaningless; keep such data in a polar
 *       projection.</li>
 *   <li>Antimeridian: longitude differences λ − λ0 are taken the short way, in (−180°, 180°], so a footprint
 *       across ±180° stays whole in the frame <em>provided the origin is on or near it</em>. The envelope
 *       centre that {@link #about(Geometry)} uses is not: the envelope of a footprint stored as 179.9999° and
 *       −179.9999° spans the whole globe and its centre is near 0°, so such a footprint needs an explicit
 *       origin. {@link #toGeographic(Geometry)} puts longitudes back into [−180°, 180°];
 *       {@link #longitude(double)} does not (λ0 + x/k, continuous across ±180°).</li>
 * </ul>
 *
 * <p>Any geometry type, including empty ones, is mapped vertex by vertex; only x and y change (z and m are
 * kept). No validity is checked or promised: the map is affine per frame apart from the longitude wrap, so a
 * valid footprint near its origin stays valid. {@link #toLocal} and {@link #toGeographic} return new
 * geometries and leave their input alone. Immutable, hence thread-safe.
 */
public final class LocalFrame {
    /** Mean Earth radius (IUGG, R1), metres. */
    public static final double EARTH_RADIUS = 6_371_008.8;

    /** The largest |latitude| of an origin, degrees: beyond it cos φ0 is too small for a useful frame. */
    public static final double MAX_LATITUDE = 89.5;

    private final double lon0;
    private final double lat0;
    private final double kx;
    private final double ky;

    private LocalFrame(double lon0, double lat0, double semiMajor, double semiMinor) {
        if (!Double.isFinite(lon0) || !Double.isFinite(lat0) || Math.abs(lat0) > MAX_LATITUDE) {
            throw new IllegalArgumentException("A local frame needs a finite origin away from the poles, not ("
                    + lon0 + ", " + lat0 + ")");
        }
        if (!Double.isFinite(semiMajor) || !Double.isFinite(semiMinor) || !(semiMinor > 0)
                || semiMinor > semiMajor) {
            throw new IllegalArgumentException("A local frame needs an ellipsoid with finite semi-axes "
                    + "0 < b <= a, not a = " + semiMajor + ", b = " + semiMinor);
        }
        double e2 = 1.0 - (semiMinor * semiMinor) / (semiMajor * semiMajor); // exactly 0 for a sphere
        double phi = Math.toRadians(lat0);
        double s = Math.sin(phi);
        double w = Math.sqrt(1.0 - e2 * s * s);
        double n = semiMajor / w; // prime-vertical radius of curvature
        double m = semiMajor * (1.0 - e2) / (w * w * w); // meridional radius of curvature
        this.lon0 = lon0;
        this.lat0 = lat0;
        this.kx = n * Math.cos(phi) * Math.PI / 180.0;
        this.ky = m * Math.PI / 180.0;
    }

    /**
     * The frame about (lon, lat) in degrees, on the sphere of radius {@link #EARTH_RADIUS}.
     *
     * @throws IllegalArgumentException non-finite or polar (|lat| &gt; {@value #MAX_LATITUDE}) origin
     */
    public static LocalFrame about(double lon, double lat) {
        return new LocalFrame(lon, lat, EARTH_RADIUS, EARTH_RADIUS);
    }

    /**
     * The frame about (lon, lat) in degrees on the ellipsoid of the given semi-axes in metres (equal axes: a
     * sphere).
     *
     * @throws IllegalArgumentException non-finite or polar origin; semi-axes not finite with 0 &lt; b ≤ a
     */
    public static LocalFrame about(double lon, double lat, double semiMajorAxis, double semiMinorAxis) {
        return new LocalFrame(lon, lat, semiMajorAxis, semiMinorAxis);
    }

    /**
     * The frame, on the sphere, about the centre of the envelope of a geometry in longitude/latitude degrees
     * (see the class doc for a footprint across the antimeridian).
     *
     * @throws NullPointerException if g is null
     * @throws IllegalArgumentException empty geometry (no centre), non-finite or polar centre
     */
    public static LocalFrame about(Geometry g) {
        Objects.requireNonNull(g, "geometry");
        Coordinate c = g.getEnvelopeInternal().centre();
        if (c == null) {
            throw new IllegalArgumentException("A local frame about an empty " + g.getGeometryType()
                    + " has no origin");
        }
        return about(c.x, c.y);
    }

    public double originLongitude() {
        return lon0;
    }

    public double originLatitude() {
        return lat0;
    }

    /** Metres per degree of longitude in the frame: N(φ0)·cos φ0·π/180. */
    public double metresPerDegreeLongitude() {
        return kx;
    }

    /** Metres per degree of latitude in the frame: M(φ0)·π/180. */
    public double metresPerDegreeLatitude() {
        return ky;
    }

    /** Metres east of the origin of a longitude in degrees, the difference taken the short way. */
    public double easting(double lon) {
        double d = lon - lon0;
        if (d > 180.0 || d <= -180.0) {
            // Math.IEEEremainder is exact, in [-180, 180] (ties to an even multiple): only -180 needs moving
            d = Math.IEEEremainder(d, 360.0);
            if (d <= -180.0) {
                d += 360.0;
            }
        }
        return d * kx;
    }

    /** Metres north of the origin of a latitude in degrees. */
    public double northing(double lat) {
        return (lat - lat0) * ky;
    }

    /** The longitude in degrees of an easting in metres: λ0 + x/k, not put back into [−180°, 180°]. */
    public double longitude(double easting) {
        return lon0 + easting / kx;
    }

    /** The latitude in degrees of a northing in metres. */
    public double latitude(double northing) {
        return lat0 + northing / ky;
    }

    /** Longitude/latitude degrees to local metres: a new geometry (input unchanged). */
    public Geometry toLocal(Geometry g) {
        return mapped(g, true);
    }

    /**
     * Local metres back to longitude/latitude degrees, longitudes put back into [−180°, 180°]: a new geometry
     * (input unchanged).
     */
    public Geometry toGeographic(Geometry g) {
        return mapped(g, false);
    }

    @Override
    public String toString() {
        return "LocalFrame[" + lon0 + ", " + lat0 + "; " + kx + " m/° lon, " + ky + " m/° lat]";
    }

    private Geometry mapped(Geometry g, boolean forward) {
        Objects.requireNonNull(g, "geometry");
        Geometry copy = g.copy();
        copy.apply(new CoordinateSequenceFilter() {
            @Override
            public void filter(CoordinateSequence seq, int i) {
                double x = seq.getX(i);
                double y = seq.getY(i);
                if (forward) {
                    seq.setOrdinate(i, 0, easting(x));
                    seq.setOrdinate(i, 1, northing(y));
                } else {
                    double lon = longitude(x);
                    if (lon > 180) {
                        lon -= 360;
                    } else if (lon < -180) {
                        lon += 360;
                    }
                    seq.setOrdinate(i, 0, lon);
                    seq.setOrdinate(i, 1, latitude(y));
                }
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
        copy.geometryChanged(); // cached envelopes are stale
        return copy;
    }
}
