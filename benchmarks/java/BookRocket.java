// The book's rocket (chapter 11: SimpleRocket, RocketSimulator, USatm76) as Java runs it,
// for benchmarks/bench_rocket.py to time beside physics/rocket.py's book_flight.
//
// Our own code (MIT, like the rest of the project), written from the equations in
// physics/rocket.py's docstring, in the shape of the book's programs: an RK4 in increment form
// that allocates its stage arrays each step, a right-hand side that builds the stage state and
// its derivative arrays on each call, and an atmosphere object that computes temperature,
// pressure and density for each stage's altitude. It prints the final altitude (to check
// that it flew the same flight) and the nanoseconds of one step after the JIT has warmed up.
//
//   java BookRocket [flights]
public final class BookRocket {
    static final double RE = 6356766.0, G0 = 9.80665, R = 287.1, P0 = 101325.0;
    static final double[] BASE = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84000};
    static final double[] LAPSE = {-0.0065, 0, 0.001, 0.0028, 0, -0.0028, -0.002, 0};
    static final double[] T0 = {288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65, 186.9};
    static final double[] PB = {101325.0, 22631.9, 5474.8, 868.0, 110.9, 66.9, 3.96, 0.373};

    static final class Air {
        double temperature, pressure, density;

        void update(double z) {
            double h = z * RE / (z + RE);
            int i = h <= BASE[1] ? 0 : 1;
            while (i < 7 && h >= BASE[i + 1]) i++;
            double dh = h - BASE[i];
            if (LAPSE[i] == 0.0) {
                temperature = T0[i];
                pressure = PB[i] * Math.exp(-G0 * dh / (R * T0[i]));
            } else {
                temperature = T0[i] + LAPSE[i] * dh;
                pressure = PB[i] * Math.pow(T0[i] / temperature, G0 / (LAPSE[i] * R));
            }
            density = pressure / (R * temperature);
        }
    }

    final int engines = 1;
    final double thrustSl = 6.67e6, thrustVac = 7.86e6, area = 0.25 * Math.PI * 100.0, cd = 0.5;
    final Air air = new Air();

    double[] rhs(double[] q, double[] dq, double ds, double scale) {
        double[] s = new double[10];
        for (int i = 0; i < 10; i++) s[i] = q[i] + scale * dq[i];
        double vx = s[0], vy = s[2], vz = s[4], z = s[5], mdot = s[6], m = s[7];
        double v = Math.sqrt(vx * vx + vy * vy + vz * vz);
        air.update(z);
        double thrust = engines * (thrustVac - (thrustVac - thrustSl) * (air.pressure / P0));
        double drag = 0.5 * cd * air.density * v * v * area;
        double g = G0 * RE * RE / Math.pow(RE + z, 2.0);
        double fx = (thrust - drag) * Math.cos(s[9]), fz = (thrust - drag) * Math.sin(s[9]) - m * g;
        double[] d = new double[10];
        d[0] = ds * fx / m; d[1] = ds * vx; d[4] = ds * fz / m; d[5] = ds * vz;
        d[7] = -ds * mdot * engines; d[9] = ds * s[8];
        return d;
    }

    double fly(double dt) {
        double burn = 150.0, mdot = 2616.0;
        double[] q = {0, 0, 0, 0, 0, 0, mdot, engines * (8371.0 + mdot * burn) + 24000.0,
                      -80.0 * Math.PI / (180.0 * burn), 0.5 * Math.PI};
        double t = 0.0;
        while (t <= burn) {
            double[] d1 = rhs(q, q, dt, 0.0), d2 = rhs(q, d1, dt, 0.5);
            double[] d3 = rhs(q, d2, dt, 0.5), d4 = rhs(q, d3, dt, 1.0);
            double[] next = new double[10];
            for (int i = 0; i < 10; i++) next[i] = q[i] + (d1[i] + 2 * d2[i] + 2 * d3[i] + d4[i]) / 6.0;
            q = next;
            t += dt;
        }
        return q[5];
    }

    public static void main(String[] args) {
        int flights = args.length > 0 ? Integer.parseInt(args[0]) : 20000;
        BookRocket rocket = new BookRocket();
        double z = 0.0;
        for (int i = 0; i < flights; i++) z += rocket.fly(1.0);  // warm-up: the JIT compiles it
        long t0 = System.nanoTime();
        for (int i = 0; i < flights; i++) z += rocket.fly(1.0);
        long ns = System.nanoTime() - t0;
        System.out.printf("altitude %.3f m, %.1f ns a step%n", rocket.fly(1.0), ns / (flights * 151.0));
        if (z == 0.0) System.out.println();  // keeps the sum, so no flight is optimised away
    }
}
