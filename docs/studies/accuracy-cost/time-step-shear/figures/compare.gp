set terminal pngcairo size 1560,1600 font 'Sans,10'
set output 'compare.png'
set datafile missing '?'
set logscale xy
set grid lc rgb '#dddddd'
set key top left font ',8'
set xlabel 'core-seconds'
set ylabel '|candidate − reference|'
set bars small
set multiplot layout 4,3 title 'accuracy against cost: |error| of each answer against core-seconds, reference laptop' noenhanced
set title 'phi_jm' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0004293914964:0.02051305446]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set format y '%.2g'
set ytics (0.00063, 0.0014, 0.003, 0.0064, 0.014)
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 1 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 0 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 0 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 0 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 2 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 2 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'phi_j_0.5233' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0007471600152:0.03871387261]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set format y '%.2g'
set ytics (0.0011, 0.0024, 0.0054, 0.012, 0.026)
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 4 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 3 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 3 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 3 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 5 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 5 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'phi_j_0.5762' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.000142265685:0.02056678356]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 7 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 6 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 6 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 6 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 8 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 8 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'friction_angle_deg' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.009258494817:2.555111403]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 10 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 9 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 9 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 9 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 11 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 11 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'M_b0' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0003939021109:0.108694007]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 13 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 12 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 12 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 12 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 14 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 14 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'M_b0.5' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0002569861838:0.07093510086]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 16 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 15 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 15 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 15 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 17 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 17 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'M_b1' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0002315522803:0.06392981126]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 19 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 18 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 18 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 18 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 20 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 20 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'csl_distance_mean' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [1.392029557e-05:0.000417608867]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set format y '%.2g'
set ytics (2e-05, 3.9e-05, 7.6e-05, 0.00015, 0.0003)
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 22 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 21 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 21 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 21 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 23 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 23 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'liquefied_fraction' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [1e-06:1]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 25 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 24 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 24 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 24 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 26 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 26 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'paired_phi_j' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0001143985423:0.006814562007]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set format y '%.2g'
set ytics (0.00017, 0.00039, 0.00088, 0.002, 0.0045)
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 28 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 27 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 27 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 27 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 29 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 29 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'paired_q_over_p' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.0005406881751:0.07120354901]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set ytics autofreq
set format y '10^{%L}'
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 31 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 30 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 30 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 30 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 32 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 32 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
set title 'paired_ln_p' noenhanced
set xrange [636.0517763:1664.462122]
set yrange [0.002980335181:0.1691349524]
set format x '%.2g'
set xtics (7e+02, 8.5e+02, 1e+03, 1.2e+03, 1.5e+03)
set format y '%.2g'
set ytics (0.0045, 0.01, 0.022, 0.05, 0.11)
set arrow 1 from 1109.641414, graph 0 to 1109.641414, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'compare.dat' index 34 u 1:2 w l lw 2 lc rgb '#cc3311' t 'Pareto front', '' index 33 u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#0077bb' t '|error| ± stat. error', '' index 33 u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index 33 u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index 35 u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index 35 u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle
unset multiplot
