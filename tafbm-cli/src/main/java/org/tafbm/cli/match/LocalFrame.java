package org.tafbm.cli.match;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Geometry;

/**
 * A local equirectangular frame in metres about a point (λ0, φ0) in degrees: x = R·(λ − λ0)·cos φ0,
 * y = R·(φ − φ0), with R the mean Earth radius 6,371,008.8 m. Over one building (well under a kilometre) its
 * scale error is far below a millimetre per metre away from the poles, so the morph, whose tolerances (the match
 * radius r in particular) are lengths, can run on geographic data in metres and the result goes back to degrees.
 * Longitude differences are taken across the antimeridian the short way.
 *
 * <p>Immutable. {@link #toLocal} and {@link #toGeographic} return new geometries and leave their input alone.
 *
 * <p>Limits: not for latitudes within a fraction of a degree of a pole (cos φ0 → 0), where it refuses.
 */
public final class LocalFrame {
    /** Mean Earth radius (IUGG), metres. */
    public static final double EARTH_RADIUS = 6_371_008.8;

    private final double lon0;
    private final double lat0;
    private final double kx;
    private final double ky;

    private LocalFrame(double lon0, double lat0) {
        if (!Double.isFinite(lon0) || !Double.isFinite(lat0) || Math.abs(lat0) > 89.5) {
            throw new IllegalArgumentException("A local frame needs a finite origin away from the poles, not ("
                    + lon0 + ", " + lat0 + ")");
        }
        this.lon0 = lon0;
        this.lat0 = lat0;
        this.ky = EARTH_RADIUS * Math.PI / 180.0;
        this.kx = ky * Math.cos(Math.toRadians(lat0));
    }

    /** The frame about (lon, lat) in degrees. @throws IllegalArgumentException non-finite or polar origin */
    public static LocalFrame about(double lon, double lat) {
        return new LocalFrame(lon, lat);
    }

    /** The frame about the centre of a geometry's envelope. */
    public static LocalFrame about(Geometry g) {
        Coordinate c = g.getEnvelopeInternal().centre();
        return new LocalFrame(c.x, c.y);
    }

    public double originLongitude() {
        return lon0;
    }

    public double originLatitude() {
        return lat0;
    }

    /** Degrees to local metres (a new geometry). */
    public Geometry toLocal(Geometry g) {
        Geometry copy = g.copy();
        copy.apply(new Filter(true));
        copy.geometryChanged();
        return copy;
    }

    /** Local metres back to degrees (a new geometry). */
    public Geometry toGeographic(Geometry g) {
        Geometry copy = g.copy();
        copy.apply(new Filter(false));
        copy.geometryChanged();
        return copy;
    }

    private final class Filter implements CoordinateSequenceFilter {
        private final boolean forward;

        Filter(boolean forward) {
            this.forward = forward;
        }

        @Override
        public void filter(CoordinateSequence seq, int i) {
            double x = seq.getX(i);
            double y = seq.getY(i);
            if (forward) {
                double dl = x - lon0;
                dl -= 360.0 * Math.rint(dl / 360.0);
                seq.setOrdinate(i, 0, dl * kx);
                seq.setOrdinate(i, 1, (y - lat0) * ky);
            } else {
                double lon = lon0 + x / kx;
                if (lon > 180) {
                    lon -= 360;
                } else if (lon < -180) {
                    lon += 360;
                }
                seq.setOrdinate(i, 0, lon);
                seq.setOrdinate(i, 1, lat0 + y / ky);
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
    }
}
