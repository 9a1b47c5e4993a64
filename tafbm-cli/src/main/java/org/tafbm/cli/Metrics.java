package org.tafbm.cli;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.cli.render.Building;
import org.tafbm.metrics.MorphEvaluation;
import org.tafbm.metrics.TurningFunctionDistance;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.scale.ScaleMapping;

/**
 * Where the command line meets the metrics of tafbm-core (the turning function distance and the evaluation of
 * Table 2), kept in one place.
 */
final class Metrics {
    private Metrics() {
    }

    /** The raw Arkin turning function distance between the outer rings of two polygons, in radians. */
    static double turningFunctionDistance(Polygon a, Polygon b) {
        return TurningFunctionDistance.distance(a, b);
    }

    /** The evaluation of already planned buildings (the demo's neighbourhood). */
    static MorphEvaluation.Result evaluate(List<Building> buildings, MorphStrategy strategy, List<Double> gs,
            ScaleMapping mapping) {
        List<MorphEvaluation.Pair> pairs = new ArrayList<>(buildings.size());
        for (Building b : buildings) {
            pairs.add(new MorphEvaluation.Pair(b.id(), b.detailed(), b.generalized()));
        }
        return MorphEvaluation.evaluate(pairs, strategy, gs, mapping);
    }
}
