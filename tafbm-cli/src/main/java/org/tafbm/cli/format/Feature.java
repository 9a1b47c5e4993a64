package org.tafbm.cli.format;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.geom.Geometry;

/**
 * One feature: an identifier for messages and for the {@code match} column (GeoPackage fid, GeoJSON feature id,
 * CSV id column, or else the 1-based position), where it came from (for messages), its attribute values by column
 * name and its geometry ({@code null} when the source had none).
 *
 * <p>Immutable (the attribute map is an unmodifiable copy; the geometry must not be mutated).
 */
public final class Feature {
    private final String id;
    private final String where;
    private final Map<String, Object> attributes;
    private final Geometry geometry;
    private final String problem;

    private Feature(String id, String where, Map<String, Object> attributes, Geometry geometry, String problem) {
        this.id = Objects.requireNonNull(id, "id");
        this.where = Objects.requireNonNull(where, "where");
        this.attributes = Collections.unmodifiableMap(new LinkedHashMap<>(attributes));
        this.geometry = geometry;
        this.problem = problem;
    }

    /**
     * @param id the identifier
     * @param where where the feature is in its source, e.g. {@code "line 12"} or {@code "fid 7"}
     * @param attributes values by column name (copied)
     * @param geometry the geometry, or {@code null}
     */
    public static Feature of(String id, String where, Map<String, Object> attributes, Geometry geometry) {
        return new Feature(id, where, attributes, geometry, null);
    }

    /**
     * A feature whose geometry could not be read: it is kept (so it is reported, never dropped), with no geometry
     * and the reader's one-line explanation.
     */
    public static Feature unreadable(String id, String where, Map<String, Object> attributes, String problem) {
        return new Feature(id, where, attributes, null, Objects.requireNonNull(problem, "problem"));
    }

    /** Why the geometry could not be read, or {@code null} when it was read (or was absent in the source). */
    public String problem() {
        return problem;
    }

    /** A copy with other attribute values and geometry, same id and origin. */
    public Feature with(Map<String, Object> newAttributes, Geometry newGeometry) {
        return new Feature(id, where, newAttributes, newGeometry, null);
    }

    public String id() {
        return id;
    }

    /** Where in its source the feature was, for messages. */
    public String where() {
        return where;
    }

    public Map<String, Object> attributes() {
        return attributes;
    }

    public Object attribute(String name) {
        return attributes.get(name);
    }

    /** The geometry, or {@code null}. */
    public Geometry geometry() {
        return geometry;
    }

    @Override
    public String toString() {
        return "Feature[" + id + " (" + where + "), " + attributes + ", "
                + (geometry == null ? "no geometry" : geometry.getGeometryType()) + "]";
    }
}
