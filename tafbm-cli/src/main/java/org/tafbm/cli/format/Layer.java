package org.tafbm.cli.format;

import java.util.List;
import java.util.Objects;

/**
 * A table of features: its name, its attribute columns in order, the features and the CRS.
 *
 * <p>{@code geometryIndex} is where a CSV writer puts the {@code wkt} column among the attribute columns (the
 * pairs contract wants {@code id,g,status,wkt,...}); the other formats keep geometry apart.
 *
 * <p>Immutable (lists are copied).
 */
public record Layer(String name, List<Column> columns, List<Feature> features, Crs crs, int geometryIndex) {

    public Layer {
        Objects.requireNonNull(name, "name");
        columns = List.copyOf(columns);
        features = List.copyOf(features);
        Objects.requireNonNull(crs, "crs");
        if (geometryIndex < 0 || geometryIndex > columns.size()) {
            throw new IllegalArgumentException("geometryIndex " + geometryIndex + " outside 0.." + columns.size());
        }
    }

    /** A layer whose CSV form has the geometry column last. */
    public static Layer of(String name, List<Column> columns, List<Feature> features, Crs crs) {
        return new Layer(name, columns, features, crs, columns.size());
    }

    public int size() {
        return features.size();
    }

    public Column column(String name) {
        for (Column c : columns) {
            if (c.name().equals(name)) {
                return c;
            }
        }
        return null;
    }
}
