package org.tafbm.morph;

import java.util.Collection;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;

/**
 * TAFBM (Li, Li &amp; Xie 2017). Placeholder: the implementation follows.
 */
public final class TafbmMorpher implements MorphStrategy {
    private final TafbmOptions options;

    public TafbmMorpher() {
        this(TafbmOptions.defaults());
    }

    public TafbmMorpher(TafbmOptions options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    public static Polygon morph(Geometry detailed, Geometry generalized, double g) {
        return new TafbmMorpher().plan(detailed, generalized).at(g);
    }

    public TafbmOptions options() {
        return options;
    }

    @Override
    public String name() {
        return "tafbm";
    }

    @Override
    public MorphPlan plan(Geometry detailed, Geometry generalized) {
        return plan(detailed, generalized, List.of());
    }

    public MorphPlan plan(Geometry detailed, Geometry generalized, Collection<Coordinate> anchors) {
        throw new UnsupportedOperationException("not yet");
    }
}
