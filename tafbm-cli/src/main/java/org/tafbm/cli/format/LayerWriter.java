package org.tafbm.cli.format;

import java.util.List;

/**
 * Writes features one at a time, so that a long morph run does not hold its whole output in memory. Open one
 * with {@link Formats#open}; {@link #close()} finishes the file.
 */
public interface LayerWriter extends AutoCloseable {

    /** Writes one feature (its attributes by the columns given at opening). @throws FormatException on I/O errors */
    void write(Feature feature);

    /**
     * Finishes the file.
     *
     * @throws FormatException on I/O errors
     */
    @Override
    void close();

    /** A one-line note for the user about the file written (the GeoJSON CRS caveat), or {@code null}. */
    default String note() {
        return null;
    }

    /** What a writer is opened with. @param geometryType the GeoPackage geometry type name (POLYGON, GEOMETRY...) */
    record Schema(String layerName, List<Column> columns, int geometryIndex, Crs crs, String geometryType) {
        public Schema {
            columns = List.copyOf(columns);
        }
    }
}
