package org.tafbm.geotools.internal;

import java.util.Optional;
import java.util.function.Function;
import java.util.logging.Level;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.api.feature.type.AttributeDescriptor;
import org.geotools.api.feature.type.GeometryDescriptor;
import org.geotools.api.referencing.crs.CoordinateReferenceSystem;
import org.geotools.process.ProcessException;
import org.geotools.referencing.CRS;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Polygonal;
import org.tafbm.morph.MorphInput;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmOptions;

/**
 * Computes the geometry {@code tafbm:Morph} draws for one feature at the g of the request.
 *
 * <ul>
 *   <li>0 &lt; g &lt; 1: the plan of the pair (a, b), taken from the shared {@link BoundedCache} or made by the
 *       strategy (TAFBM), evaluated at g; geographic data in the core's local metric frame
 *       ({@link FrameFactory}, {@link org.tafbm.frame.GeographicMorpher}). A fallback reported by the plan
 *       ({@link MorphResult#isFallback()} or {@link MorphPlan#fallback()}) is drawn and logged once per feature
 *       id.</li>
 *   <li>g = 1 or g = 0: a or b itself (what a plan gives there), without planning.</li>
 *   <li>A pair that cannot be morphed (a or b null, empty, not polygonal, of several parts, invalid, with
 *       non-finite coordinates, geographic with coordinates that are no longitude or latitude, or centred within
 *       half a degree of a pole, where there is no local metric frame, or the strategy failed on it): the best
 *       geometry available for g: a when g ≥ ½, b otherwise, the other one if the preferred one is not a valid
 *       polygonal geometry, and as a last resort whichever of the two is present, as it is. Logged once per
 *       feature id.</li>
 *   <li>A schema without one of the two attributes: every feature gets its available geometry; logged once per
 *       feature type.</li>
 * </ul>
 *
 * <p>The result is shaped to the binding of the default geometry (a polygon becomes a one-part MultiPolygon for
 * a MultiPolygon attribute, and back) and carries a's SRID and user data. Inputs are never changed.
 *
 * <p>Thread-safe: immutable apart from the shared thread-safe cache and log. The cache key is
 * {@link PlanKey}: a coordinate hash and, on a hit, a full comparison of both geometries. Not API.
 */
public final class FeatureMorpher {
    private final MorphSettings settings;
    private final SimpleFeatureType schema;
    private final String detailedName;
    private final String generalizedName;
    private final String schemaProblem;
    private final Class<?> binding;
    private final FrameFactory frames;
    private final Function<TafbmOptions, MorphStrategy> strategies;
    private final String context;
    private final BoundedCache<PlanKey, PlanEntry> plans;
    private final OnceLog log;

    /**
     * @throws ProcessException if the schema has no default geometry, or the two geometry attributes are in
     *     different CRSs, or the data is in a geographic CRS whose axes cannot be read
     */
    public FeatureMorpher(MorphSettings settings, SimpleFeatureType schema,
            Function<TafbmOptions, MorphStrategy> strategies, BoundedCache<PlanKey, PlanEntry> plans, OnceLog log) {
        this.settings = settings;
        this.schema = schema;
        this.strategies = strategies;
        this.plans = plans;
        this.log = log;
        GeometryDescriptor defaultGeometry = schema.getGeometryDescriptor();
        if (defaultGeometry == null) {
            throw new ProcessException("tafbm:Morph: the features of " + schema.getTypeName()
                    + " have no default geometry to replace with the morph");
        }
        this.binding = defaultGeometry.getType().getBinding();
        this.detailedName = settings.detailedAttribute() == null ? defaultGeometry.getLocalName()
                : settings.detailedAttribute();
        this.generalizedName = settings.generalizedAttribute();
        String problem = checkAttribute(detailedName, "detailedGeometry");
        String problem2 = checkAttribute(generalizedName, "generalizedGeometry");
        this.schemaProblem = problem != null ? problem : problem2;
        if (schemaProblem != null) {
            log.log("schema:" + schema.getName() + ":" + detailedName + ":" + generalizedName, Level.WARNING,
                    "tafbm:Morph: " + schemaProblem + "; the features of " + schema.getTypeName()
                            + " are drawn with the geometry they have, unmorphed");
        }
        CoordinateReferenceSystem crs = crsOf(detailedName);
        CoordinateReferenceSystem crsB = crsOf(generalizedName);
        if (crs != null && crsB != null && !CRS.equalsIgnoreMetadata(crs, crsB)) {
            throw new ProcessException("tafbm:Morph: the detailed geometry " + detailedName + " and the generalized "
                    + "geometry " + generalizedName + " of " + schema.getTypeName() + " are in different CRSs ("
                    + CRS.toSRS(crs) + ", " + CRS.toSRS(crsB) + "); bring both into one CRS (e.g. ST_Transform in "
                    + "the database view)");
        }
        if (crs == null) {
            crs = crsB != null ? crsB : schema.getCoordinateReferenceSystem();
        }
        try {
            this.frames = FrameFactory.forCrs(crs);
        } catch (IllegalArgumentException e) {
            throw new ProcessException("tafbm:Morph: " + e.getMessage());
        }
        TafbmOptions o = settings.options();
        // everything a plan depends on besides the two geometries: the strategy, all its options, the frame
        // interned: every request's keys share one instance, so a hit's context comparison is a reference test
        this.context = (strategies.apply(o).name() + "|" + o + "|" + frames.id()).intern();
    }

    private String checkAttribute(String name, String param) {
        AttributeDescriptor d = schema.getDescriptor(name);
        if (d == null) {
            return "parameter " + param + " names the attribute '" + name + "', which " + schema.getTypeName()
                    + " does not have (or the query did not fetch)";
        }
        if (!(d instanceof GeometryDescriptor)) {
            return "parameter " + param + " names the attribute '" + name + "' of " + schema.getTypeName()
                    + ", which is not a geometry";
        }
        return null;
    }

    private CoordinateReferenceSystem crsOf(String name) {
        AttributeDescriptor d = schema.getDescriptor(name);
        return d instanceof GeometryDescriptor gd ? gd.getCoordinateReferenceSystem() : null;
    }

    /** The schema of the output (the input's). */
    public SimpleFeatureType schema() {
        return schema;
    }

    /** The local frame factory chosen for the data. */
    public FrameFactory frames() {
        return frames;
    }

    /** A per-iterator helper (one per reader thread). */
    public Session session() {
        return new Session();
    }

    /** Morphs features one after another on one thread. */
    public final class Session {
        // where a and b are in the features' type, found once per type (a reader's features share one)
        private SimpleFeatureType type;
        private int detailedIndex;
        private int generalizedIndex;

        private Session() {
        }

        /** The geometry to draw for the feature (see the class doc); may be null if it has none at all. */
        public Geometry morph(SimpleFeature f) {
            locate(f.getFeatureType());
            Geometry a = geometry(f, detailedIndex);
            Geometry b = geometry(f, generalizedIndex);
            double g = settings.g();
            if (schemaProblem != null) {
                return shaped(best(a, b, g), false, a, b);
            }
            if (g >= 1.0 || g <= 0.0) {
                Geometry chosen = best(a, b, g);
                if (chosen != (g >= 1.0 ? a : b)) {
                    String role = g >= 1.0 ? "detailed" : "generalized";
                    warn(f, "its " + role + " geometry is not usable (" + problem(g >= 1.0 ? a : b, role) + ")",
                            chosen, a);
                }
                return shaped(chosen, false, a, b);
            }
            String cheap = cheapProblem(a, "detailed");
            if (cheap == null) {
                cheap = cheapProblem(b, "generalized");
            }
            if (cheap != null) {
                Geometry chosen = best(a, b, g);
                warn(f, "it cannot be morphed (" + cheap + ")", chosen, a);
                return shaped(chosen, false, a, b);
            }
            PlanEntry entry = entry(a, b);
            if (entry.plan() == null) {
                Geometry chosen = best(a, b, g);
                warn(f, "it cannot be morphed (" + entry.reason() + ": " + entry.message() + ")", chosen, a);
                return shaped(chosen, false, a, b);
            }
            try {
                MorphResult r = entry.plan().evaluate(g);
                Geometry out = r.geometry(); // plans hand out new geometries, never a or b themselves
                Optional<String> whole = entry.plan().fallback();
                if (r.isFallback() || whole.isPresent()) {
                    log.log(f.getID(), Level.INFO, "tafbm:Morph: feature " + f.getID() + " is drawn with a fallback "
                            + "of the morph at g=" + g + ": " + (r.isFallback() ? r.reason() : whole.get()));
                }
                return shaped(out, true, a, b);
            } catch (RuntimeException e) {
                Geometry chosen = best(a, b, g);
                warn(f, "the morph at g=" + g + " failed (" + e + ")", chosen, a);
                return shaped(chosen, false, a, b);
            }
        }

        /** Finds a and b in the type unless it is the last feature's. */
        private void locate(SimpleFeatureType t) {
            if (t != type) {
                detailedIndex = t.indexOf(detailedName);
                generalizedIndex = t.indexOf(generalizedName);
                type = t;
            }
        }
    }

    /** The pair's cached plan, or a new one, cached. */
    private PlanEntry entry(Geometry a, Geometry b) {
        try {
            // the lookup key holds a and b themselves; only a miss copies them into the stored key
            PlanKey key = new PlanKey(a, b, context);
            PlanEntry entry = plans.getIfPresent(key);
            if (entry == null) {
                entry = plan(a, b);
                plans.putIfAbsent(key.detached(), entry);
            }
            return entry;
        } catch (RuntimeException e) {
            return PlanEntry.failed("key-error", e.toString());
        }
    }

    private PlanEntry plan(Geometry a, Geometry b) {
        try {
            // geographic data: the core's local frame, the CLI's too; r and every length stay metres
            return PlanEntry.ok(frames.frame(strategies.apply(settings.options())).plan(a, b));
        } catch (MorphInputException e) {
            return PlanEntry.failed(e.reason(), e.getMessage());
        } catch (RuntimeException e) {
            // one pair the strategy cannot handle must not fail the map: remembered like bad input
            return PlanEntry.failed("morph-error", e.toString());
        }
    }

    private void warn(SimpleFeature f, String why, Geometry chosen, Geometry a) {
        String drawn = chosen == null ? "is passed without a geometry"
                : chosen == a ? "is drawn with its detailed geometry, unmorphed"
                : "is drawn with its generalized geometry, unmorphed";
        log.log(f.getID(), Level.WARNING, "tafbm:Morph: feature " + f.getID() + " of " + schema.getTypeName() + " "
                + drawn + ": " + why);
    }

    /** The attribute at index i of the feature's type (-1: the type has none of that name) if a geometry. */
    private static Geometry geometry(SimpleFeature f, int i) {
        if (i < 0) {
            return null;
        }
        Object v = f.getAttribute(i);
        return v instanceof Geometry g ? g : null;
    }

    /** Why a or b cannot even be tried (null if it can); the full checks are the strategy's. */
    private static String cheapProblem(Geometry g, String role) {
        if (g == null) {
            return "null-" + role;
        }
        if (g.isEmpty()) {
            return "empty-" + role;
        }
        if (!(g instanceof Polygon || g instanceof MultiPolygon)) {
            return "not-polygonal-" + role + " (" + g.getGeometryType() + ")";
        }
        return null;
    }

    /** Why a geometry is not a usable footprint, in the reason codes of the core's input checks. */
    private static String problem(Geometry g, String role) {
        try {
            MorphInput.polygon(g, role);
            return "ok-" + role;
        } catch (MorphInputException e) {
            return e.reason() + ": " + e.getMessage();
        }
    }

    /** The best geometry for g: the preferred one if usable, else the other if usable, else any present. */
    static Geometry best(Geometry a, Geometry b, double g) {
        Geometry first = g >= 0.5 ? a : b;
        Geometry second = g >= 0.5 ? b : a;
        if (usable(first)) {
            return first;
        }
        if (usable(second)) {
            return second;
        }
        if (first != null && !first.isEmpty()) {
            return first;
        }
        if (second != null && !second.isEmpty()) {
            return second;
        }
        return first != null ? first : second;
    }

    private static boolean usable(Geometry g) {
        return g != null && !g.isEmpty() && g instanceof Polygonal && g.isValid();
    }

    /**
     * Fits the geometry to the default geometry's binding. A freshly computed morph gets a's SRID and user data;
     * a or b themselves (and their parts) are passed as they are, never changed.
     */
    private Geometry shaped(Geometry out, boolean fresh, Geometry a, Geometry b) {
        if (out == null) {
            return null;
        }
        if (fresh) {
            Geometry source = a != null ? a : b;
            out.setSRID(source.getSRID());
            if (out.getUserData() == null) {
                out.setUserData(source.getUserData());
            }
        }
        if (binding.isInstance(out)) {
            return out;
        }
        if (out instanceof Polygon p && binding.isAssignableFrom(MultiPolygon.class)) {
            Geometry wrapped = p.getFactory().createMultiPolygon(new Polygon[] {p});
            wrapped.setSRID(out.getSRID());
            wrapped.setUserData(out.getUserData());
            return wrapped;
        }
        if (out instanceof MultiPolygon mp && mp.getNumGeometries() == 1 && binding.isAssignableFrom(Polygon.class)) {
            return mp.getGeometryN(0);
        }
        return out;
    }

    /** A cached plan (in the data's coordinates), or why the pair cannot be planned. Immutable. */
    public record PlanEntry(MorphPlan plan, String reason, String message) {
        static PlanEntry ok(MorphPlan plan) {
            return new PlanEntry(plan, null, null);
        }

        static PlanEntry failed(String reason, String message) {
            return new PlanEntry(null, reason, message);
        }
    }
}
