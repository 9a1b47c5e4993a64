package org.tafbm.geotools.internal;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.geotools.api.data.Query;
import org.geotools.api.filter.Filter;
import org.geotools.api.filter.FilterFactory;
import org.geotools.api.filter.expression.Expression;
import org.geotools.api.filter.expression.PropertyName;
import org.geotools.api.filter.spatial.BBOX;
import org.geotools.api.geometry.BoundingBox;
import org.geotools.factory.CommonFactoryFinder;
import org.geotools.filter.visitor.DuplicatingFilterVisitor;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.geotools.util.factory.Hints;

/**
 * What {@code tafbm:Morph.invertQuery} does to the renderer's query, so that every building whose detailed,
 * generalized or morphed shape can be in view is fetched, with both of its geometries, exactly:
 *
 * <ol>
 *   <li><b>Properties.</b> When the query lists properties (StreamingRenderer lists the style's attributes,
 *       which name only the default geometry), the generalized attribute and, if named, the detailed attribute
 *       are added. A query for all properties is left so.</li>
 *   <li><b>Bounding boxes.</b> Every BBOX in the filter (the renderer's view, possibly one per wrapped world
 *       copy) on property P becomes {@code BBOX(P, E') OR BBOX(generalized, E') [OR BBOX(detailed, E')]}, where
 *       E' is the box widened on every side by {@value #MARGIN_SHARE} × its longer side. The OR keeps a building
 *       whose b is in view though its a is not (exactly what is drawn at g = 0); the margin covers a morph that
 *       lies between a and b. Why a share of the view: at an intermediate scale (T_a &lt; T &lt; T_b) the view
 *       is at least 256 px × 0.28 mm × T_a wide (717 m for a 256-pixel tile at 1:10,000), so the margin is at
 *       least 36 m there, more than the largest distance between a and b in the bundled NLS Helsinki pairs
 *       (discrete Hausdorff distance 35.0 m, largest envelope edge offset 26.8 m over 574 pairs). The share is
 *       unit-free, so it works in metres, feet and degrees alike.</li>
 *   <li><b>Hints.</b> Geometry generalization / simplification hints (which StreamingRenderer sets when the
 *       store supports them) are removed: the morph needs the real footprints, and a plan made of simplified
 *       ones would change with every zoom level and miss the plan cache.</li>
 * </ol>
 *
 * <p>The given query is not changed; a new one is returned. Not API.
 */
public final class QueryInverter {
    /** The margin added on each side of a view box, as a share of the box's longer side. */
    public static final double MARGIN_SHARE = 0.05;

    private static final FilterFactory FF = CommonFactoryFinder.getFilterFactory(null);

    private QueryInverter() {
    }

    /**
     * @param detailed the detailed attribute, or null for the default geometry
     * @param generalized the generalized attribute
     */
    public static Query invert(Query target, String detailed, String generalized) {
        Query q = new Query(target);
        if (!target.retrieveAllProperties()) {
            List<PropertyName> props = new ArrayList<>(target.getProperties());
            addIfAbsent(props, generalized);
            if (detailed != null) {
                addIfAbsent(props, detailed);
            }
            q.setProperties(props);
        }
        Filter f = target.getFilter();
        if (f != null) {
            q.setFilter((Filter) f.accept(new Widening(detailed, generalized), null));
        }
        Hints hints = new Hints();
        if (target.getHints() != null) {
            hints.putAll(target.getHints());
        }
        hints.remove(Hints.GEOMETRY_GENERALIZATION);
        hints.remove(Hints.GEOMETRY_SIMPLIFICATION);
        hints.remove(Hints.GEOMETRY_DISTANCE);
        q.setHints(hints);
        return q;
    }

    /**
     * The whole-map form ({@code generalizedId} given): every BBOX on P becomes
     * {@code BBOX(P, E') OR BBOX(detailed, E') OR BBOX(generalized, E' ⊕ M)}, with E' the box widened as above
     * and M = {@code groupMargin} along each axis (metres turned into degrees for geographic data, at the box's
     * latitude farthest from the equator). A row whose detailed geometry lies within M of its generalized
     * geometry's envelope is then fetched whenever any row of its group is, since every row of a group carries
     * the group's generalized geometry: each group the view touches comes whole. All properties are fetched:
     * the output carries the input's attributes, and the default angle attribute depends on the feature type,
     * which a query does not know. Geometry hints are removed as above.
     *
     * @param detailed the detailed attribute, or null for the default geometry
     */
    public static Query invertMap(Query target, String detailed, String generalized, double groupMargin) {
        Query q = invert(target, detailed, generalized);
        q.setProperties(Query.ALL_PROPERTIES);
        Filter f = target.getFilter();
        if (f != null) {
            q.setFilter((Filter) f.accept(new Widening(detailed, generalized, groupMargin), null));
        }
        return q;
    }

    private static ReferencedEnvelope widened(BoundingBox box, double dx, double dy) {
        return new ReferencedEnvelope(box.getMinX() - dx, box.getMaxX() + dx, box.getMinY() - dy,
                box.getMaxY() + dy, box.getCoordinateReferenceSystem());
    }

    private static void addIfAbsent(List<PropertyName> props, String name) {
        for (PropertyName p : props) {
            if (name.equals(p.getPropertyName())) {
                return;
            }
        }
        props.add(FF.property(name));
    }

    /**
     * Rewrites each BBOX; copies everything else (DuplicatingFilterVisitor). Pair mode (groupMargin negative): the
     * box widened on P, the generalized and the detailed attribute; whole-map mode ({@link #invertMap}): the
     * generalized attribute's box widened by the group margin as well.
     */
    static final class Widening extends DuplicatingFilterVisitor {
        private final String detailed;
        private final String generalized;
        private final double groupMargin;

        Widening(String detailed, String generalized) {
            this(detailed, generalized, -1);
        }

        Widening(String detailed, String generalized, double groupMargin) {
            super(FF);
            this.detailed = detailed;
            this.generalized = generalized;
            this.groupMargin = groupMargin;
        }

        @Override
        public Object visit(BBOX filter, Object extraData) {
            BoundingBox box = filter.getBounds();
            if (box == null || box.isEmpty()) {
                return super.visit(filter, extraData);
            }
            double m = MARGIN_SHARE * Math.max(box.getWidth(), box.getHeight());
            ReferencedEnvelope wide = widened(box, m, m);
            boolean map = groupMargin >= 0;
            Set<String> names = new LinkedHashSet<>();
            Expression e1 = filter.getExpression1();
            List<Filter> parts = new ArrayList<>();
            if (e1 instanceof PropertyName p) {
                names.add(p.getPropertyName());
            } else {
                parts.add(FF.bbox(visit(e1, extraData), wide, filter.getMatchAction()));
            }
            if (!map) {
                names.add(generalized);
            }
            if (detailed != null) {
                names.add(detailed);
            }
            if (map) {
                names.remove(generalized);
            }
            for (String n : names) {
                parts.add(FF.bbox(FF.property(n), wide, filter.getMatchAction()));
            }
            if (map) {
                double[] group = margins(wide);
                parts.add(FF.bbox(FF.property(generalized), widened(wide, group[0], group[1]),
                        filter.getMatchAction()));
            }
            return parts.size() == 1 ? parts.get(0) : FF.or(parts);
        }

        /** groupMargin along each axis in the box's units; map units when its CRS cannot be read. */
        private double[] margins(ReferencedEnvelope box) {
            try {
                return FrameFactory.forCrs(box.getCoordinateReferenceSystem()).margins(groupMargin, box);
            } catch (IllegalArgumentException e) {
                return new double[] {groupMargin, groupMargin};
            }
        }
    }
}
