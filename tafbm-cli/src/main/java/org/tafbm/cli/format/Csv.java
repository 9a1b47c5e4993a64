package org.tafbm.cli.format;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.util.ArrayList;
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
        BufferedReader in = reader instanceof BufferedReader b ? b : new BufferedReader(reader);
        List<Record> out = new ArrayList<>();
        long line = 1;
        long start = 1;
        long quoteLine = 0;
        List<String> rec = new ArrayList<>();
        StringBuilder field = new StringBuilder();
        boolean quoted = false;
        boolean any = false;
        int c;
        while ((c = in.read()) != -1) {
            char ch = (char) c;
            if (quoted) {
                if (ch == '"') {
                    in.mark(1);
                    int next = in.read();
                    if (next == '"') {
                        field.append('"');
                    } else {
                        quoted = false;
                        if (next != -1) {
                            in.reset();
                        }
                    }
                } else {
                    if (ch == '\n') {
                        line++;
                    }
                    field.append(ch);
                }
                continue;
            }
            switch (ch) {
                case '"' -> {
                    quoted = true;
                    quoteLine = line;
                    any = true;
                }
                case ',' -> {
                    rec.add(field.toString());
                    field.setLength(0);
                    any = true;
                }
                case '\r' -> { }
                case '\n' -> {
                    if (any || field.length() > 0) {
                        rec.add(field.toString());
                        out.add(new Record(start, List.copyOf(rec)));
                    }
                    rec = new ArrayList<>();
                    field.setLength(0);
                    any = false;
                    line++;
                    start = line;
                }
                default -> {
                    field.append(ch);
                    any = true;
                }
            }
        }
        if (quoted) {
            throw new FormatException(name + ": line " + quoteLine + ": a quoted field is not closed");
        }
        if (any || field.length() > 0) {
            rec.add(field.toString());
            out.add(new Record(start, List.copyOf(rec)));
        }
        return out;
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
