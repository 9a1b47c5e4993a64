package org.tafbm.cli.format;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.util.List;

/**
 * RFC 4180 comma-separated values: a reader that keeps the line each record starts on (fields may hold commas,
 * doubled quotes and line breaks) and a writer that quotes exactly the fields that need it and ends records with
 * CRLF, as the RFC says.
 */
public final class Csv {

    /** One record and the 1-based line it starts on. */
    public record Record(long line, List<String> fields) {
        public String field(int i) {
            return i < fields.size() ? fields.get(i) : "";
        }
    }

    private Csv() {
    }

    /**
     * Reads all records. A blank line gives no record.
     *
     * @param name names the source in messages
     * @throws FormatException for a quoted field that is not closed (naming the line it opened on)
     */
    public static List<Record> read(Reader reader, String name) throws IOException {
        try {
            // one RFC 4180 reader for the whole project: tafbm-core's
            return org.tafbm.io.PairsCsv.records(reader, name).stream()
                    .map(r -> new Record(r.line(), r.fields())).toList();
        } catch (org.tafbm.io.PairsCsv.PairsFormatException e) {
            throw new FormatException(e.getMessage());
        }
    }

    /** Writes one record, quoting fields that hold a comma, a quote, CR or LF; ends it with CRLF. */
    public static void writeRecord(Writer w, List<String> fields) throws IOException {
        for (int i = 0; i < fields.size(); i++) {
            if (i > 0) {
                w.write(',');
            }
            w.write(quote(fields.get(i)));
        }
        w.write("\r\n");
    }

    /** The field as RFC 4180 wants it: quoted (with doubled quotes) when needed, else as is. */
    public static String quote(String field) {
        if (field == null) {
            return "";
        }
        boolean needs = false;
        for (int i = 0; i < field.length() && !needs; i++) {
            char ch = field.charAt(i);
            needs = ch == ',' || ch == '"' || ch == '\r' || ch == '\n';
        }
        return needs ? '"' + field.replace("\"", "\"\"") + '"' : field;
    }
}
