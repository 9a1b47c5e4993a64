package org.tafbm.map;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * The precomputed morph of a whole map, made by {@link MapMorpher}: one {@link FeaturePlan} per map feature.
 * Immutable and thread-safe. {@link #evaluate(double)} gives the drawn map at g: g = 1 the detailed map (every
 * detailed feature once, an n:1 group as the union of its members), g = 0 the generalized map (every generalized
 * polygon exactly, every generalized point as that point, nothing else).
 *
 * <p>Cost of an evaluation: the pair morphs' O(m) each, a scale (and an overlay where it is concave) per shrinking
 * or growing feature, and two buffers and three overlays per n:1 group (O(n log n) in its vertices), which make
 * nearly all of the time on the bundled map.
 */
public final class MapPlan {
    private final List<FeaturePlan> features;
    private final MapMatching matching;
    private final MapOptions options;

    MapPlan(List<FeaturePlan> features, MapMatching matching, MapOptions options) {
        this.features = List.copyOf(features);
        this.matching = matching;
        this.options = options;
    }

    /** One plan per map feature, in the matching's order. */
    public List<FeaturePlan> features() {
        return features;
    }

    /** The relations the plan was made from, with the notes on features in none. */
    public MapMatching matching() {
        return matching;
    }

    public MapOptions options() {
        return options;
    }

    /**
     * The drawn map at g, in the order of {@link #features()}; features not drawn at g are left out.
     *
     * @throws IllegalArgumentException if g is NaN or outside [0, 1]
     */
    public List<MorphedFeature> evaluate(double g) {
        FeaturePlan.checkG(g);
        List<MorphedFeature> out = new ArrayList<>(features.size());
        for (FeaturePlan f : features) {
            Optional<MorphedFeature> m = f.evaluate(g);
            m.ifPresent(out::add);
        }
        return out;
    }

    /** The drawn map at the scale 1:scaleDenominator ({@link MapOptions#scales()} maps it to g, clamped). */
    public List<MorphedFeature> evaluateAtScale(double scaleDenominator) {
        return evaluate(options.scales().g(scaleDenominator));
    }
}
