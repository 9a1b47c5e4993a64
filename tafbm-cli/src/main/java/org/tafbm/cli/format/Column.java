package org.tafbm.cli.format;

import java.util.Locale;
import java.util.Objects;

/**
 * An attribute column of a layer: its name, its kind and, when it came from a GeoPackage, the declared SQL type
 * (so that a GeoPackage-to-GeoPackage run keeps {@code MEDIUMINT}, {@code DATETIME} and the like).
 *
 * @param name the column name as in the source
 * @param kind the value kind, which fixes the Java type of values: {@code Long}, {@code Double}, {@code Boolean},
 *     {@code String} (or {@code null})
 * @param declaredType the SQL type to write into a GeoPackage
 */
public record Column(String name, Kind kind, String declaredType) {

    /** The value kinds the formats share. */
    public enum Kind {
        INTEGER("INTEGER"), REAL("REAL"), BOOLEAN("BOOLEAN"), TEXT("TEXT");

        private final String sql;

        Kind(String sql) {
            this.sql = sql;
        }

        /** The GeoPackage (SQLite) type for the kind. */
        public String sql() {
            return sql;
        }
    }

    public Column {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        if (declaredType == null || declaredType.isBlank()) {
            declaredType = kind.sql();
        }
    }

    public static Column of(String name, Kind kind) {
        return new Column(name, kind, kind.sql());
    }

    /** The kind of a GeoPackage column type (GeoPackage 1.2, table 1: its data types). */
    public static Kind kindOfSql(String declared) {
        String t = declared == null ? "" : declared.trim().toUpperCase(Locale.ROOT);
        if (t.equals("BOOLEAN")) {
            return Kind.BOOLEAN;
        }
        if (t.contains("INT")) {
            return Kind.INTEGER;
        }
        if (t.contains("REAL") || t.contains("FLOA") || t.contains("DOUB") || t.contains("NUMERIC")) {
            return Kind.REAL;
        }
        return Kind.TEXT;
    }
}
