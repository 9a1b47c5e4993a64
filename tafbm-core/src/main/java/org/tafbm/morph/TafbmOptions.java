package org.tafbm.morph;

/**
 * The tolerances of {@link TafbmMorpher}: immutable, with defaults that work on real building data without
 * tuning (chosen on the NLS Helsinki 1:50k pairs; see the project's README).
 *
 * <ul>
 *   <li><b>δ</b>, the angle tolerance of eq. 7 and 8 in degrees: a side of a whose direction is within δ of its
 *       b side's is homogeneous (it grows into b's side), otherwise heterogeneous (it shrinks away).
 *       Default {@value #DEFAULT_ANGLE_TOLERANCE}°.</li>
 *   <li><b>r</b>, the matching radius of section 3.3 in map units: a vertex of b is matched to the nearest
 *       vertex of a within r. {@code NaN} (the default) means relative to the footprint:
 *       {@value #DEFAULT_RELATIVE_RADIUS} × √(area of b), so the same default works in metres or feet and for
 *       small and large buildings.</li>
 * </ul>
 */
public final class TafbmOptions {
    /** Default δ in degrees. */
    public static final double DEFAULT_ANGLE_TOLERANCE = 20.0;
    /** Default r as a multiple of √(area of b), used when no absolute radius is set. */
    public static final double DEFAULT_RELATIVE_RADIUS = 0.5;

    private static final TafbmOptions DEFAULTS = new TafbmOptions(DEFAULT_ANGLE_TOLERANCE, Double.NaN);

    private final double angleTolerance;
    private final double matchRadius;

    private TafbmOptions(double angleTolerance, double matchRadius) {
        this.angleTolerance = angleTolerance;
        this.matchRadius = matchRadius;
    }

    /** The defaults: δ = {@value #DEFAULT_ANGLE_TOLERANCE}°, r relative to the footprint. */
    public static TafbmOptions defaults() {
        return DEFAULTS;
    }

    /** δ in degrees. */
    public double angleTolerance() {
        return angleTolerance;
    }

    /** r in map units, or {@code NaN} for the relative default. */
    public double matchRadius() {
        return matchRadius;
    }

    /**
     * @param degrees δ in degrees, in [0, 90)
     * @throws IllegalArgumentException outside [0, 90) or NaN
     */
    public TafbmOptions withAngleTolerance(double degrees) {
        if (!(degrees >= 0 && degrees < 90)) {
            throw new IllegalArgumentException("Angle tolerance δ must be in [0, 90) degrees, not " + degrees);
        }
        return new TafbmOptions(degrees, matchRadius);
    }

    /**
     * @param radius r in map units, positive and finite; or {@code NaN} for the relative default
     * @throws IllegalArgumentException if not positive or infinite
     */
    public TafbmOptions withMatchRadius(double radius) {
        if (!Double.isNaN(radius) && !(radius > 0 && Double.isFinite(radius))) {
            throw new IllegalArgumentException("Match radius r must be positive and finite (or NaN for the default), not "
                    + radius);
        }
        return new TafbmOptions(angleTolerance, radius);
    }

    /** r for a pair whose b has the given area. */
    double radiusFor(double areaOfB) {
        return Double.isNaN(matchRadius) ? DEFAULT_RELATIVE_RADIUS * Math.sqrt(areaOfB) : matchRadius;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TafbmOptions t && Double.compare(t.angleTolerance, angleTolerance) == 0
                && Double.compare(t.matchRadius, matchRadius) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(angleTolerance) * 31 + Double.hashCode(matchRadius);
    }

    @Override
    public String toString() {
        return "TafbmOptions[δ=" + angleTolerance + "°, r=" + (Double.isNaN(matchRadius)
                ? DEFAULT_RELATIVE_RADIUS + "·√area(b)" : matchRadius) + "]";
    }
}
