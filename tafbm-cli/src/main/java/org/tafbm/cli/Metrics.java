package org.tafbm.cli;

import org.locationtech.jts.geom.Polygon;

/**
 * Where the command line meets the metrics of tafbm-core (the turning function distance and the evaluation of
 * Table 2). Kept in one place so that wiring them is a change here only.
 */
final class Metrics {
    private Metrics() {
    }

    /** Whether this build has the metrics. */
    static boolean available() {
        return false;
    }

    /**
     * The raw Arkin turning function distance between two polygons, in radians.
     *
     * @throws CliException when this build has no turning function distance
     */
    static double turningFunctionDistance(Polygon a, Polygon b) {
        throw notAvailable("the turning function distance (org.tafbm.metrics.TurningFunctionDistance)");
    }

    static CliException notAvailable(String what) {
        return new CliException(what + " is not available in this build", 1);
    }
}
