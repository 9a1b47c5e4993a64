package org.tafbm.cli.format;

import java.math.BigDecimal;

/** How attribute values become text (CSV) and back. */
public final class Values {
    private Values() {
    }

    /**
     * The text of a value: {@code ""} for null or a non-finite double, integers as digits, doubles in plain
     * notation with no trailing zeros ({@code 0.05}, {@code 1}, {@code 30000}).
     */
    public static String text(Object v) {
        if (v == null) {
            return "";
        }
        if (v instanceof Double d) {
            return number(d);
        }
        if (v instanceof Float f) {
            return number(f.doubleValue());
        }
        if (v instanceof byte[] bytes) {
            StringBuilder sb = new StringBuilder(bytes.length * 2);
            for (byte b : bytes) {
                sb.append(Character.forDigit((b >> 4) & 0xF, 16)).append(Character.forDigit(b & 0xF, 16));
            }
            return sb.toString();
        }
        return v.toString();
    }

    /** A double in plain notation, shortest form that reads back the same; {@code ""} when not finite. */
    public static String number(double d) {
        if (!Double.isFinite(d)) {
            return "";
        }
        if (d == 0) {
            return "0";
        }
        return BigDecimal.valueOf(d).stripTrailingZeros().toPlainString();
    }

    /** The value of a CSV field for a column of the kind ({@code null} for an empty field). */
    public static Object parse(String text, Column.Kind kind) {
        if (text == null || text.isEmpty()) {
            return null;
        }
        return switch (kind) {
            case INTEGER -> Long.parseLong(text.trim());
            case REAL -> Double.parseDouble(text.trim());
            case BOOLEAN -> Boolean.parseBoolean(text.trim());
            case TEXT -> text;
        };
    }

    /** The narrowest kind that holds every non-empty text exactly (integers only in canonical form). */
    public static Column.Kind infer(Iterable<String> texts) {
        boolean allLong = true;
        boolean allDouble = true;
        boolean any = false;
        for (String t : texts) {
            if (t == null || t.isEmpty()) {
                continue;
            }
            any = true;
            if (allLong) {
                try {
                    allLong = Long.toString(Long.parseLong(t)).equals(t);
                } catch (NumberFormatException e) {
                    allLong = false;
                }
            }
            if (allDouble && !allLong) {
                try {
                    double d = Double.parseDouble(t);
                    // keep text such as "NaN", "Infinity", "0x1p3" or "007" as text
                    allDouble = Double.isFinite(d) && t.matches("[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?")
                            && !t.matches("[-+]?0\\d.*");
                } catch (NumberFormatException e) {
                    allDouble = false;
                }
            }
            if (!allLong && !allDouble) {
                return Column.Kind.TEXT;
            }
        }
        if (!any) {
            return Column.Kind.TEXT;
        }
        return allLong ? Column.Kind.INTEGER : Column.Kind.REAL;
    }
}
