// render_icon SVG OUTDIR SIZE...: the application icon as OUTDIR/<SIZE>.png
// for each size, for the hicolor icon theme (packaging/CMakeLists.txt). A
// build-time tool: Qt's SVG renderer is a dependency already, so no other
// rasterizer is needed, and no display either (it paints into a QImage).
#include <QImage>
#include <QPainter>
#include <QString>
#include <QSvgRenderer>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: render_icon SVG OUTDIR SIZE...\n");
    return 2;
  }
  QSvgRenderer renderer(QString::fromLocal8Bit(argv[1]));
  if (!renderer.isValid()) {
    std::fprintf(stderr, "render_icon: %s is not an SVG Qt can read\n", argv[1]);
    return 1;
  }
  const QString out_dir = QString::fromLocal8Bit(argv[2]);
  for (int i = 3; i < argc; ++i) {
    const int size = std::atoi(argv[i]);
    if (size < 1 || size > 4096) {
      std::fprintf(stderr, "render_icon: size %s is not 1 to 4096 pixels\n", argv[i]);
      return 2;
    }
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      renderer.render(&painter);
    }
    const QString file = out_dir + "/" + QString::number(size) + ".png";
    if (!image.save(file, "PNG")) {
      std::fprintf(stderr, "render_icon: cannot write %s\n", qPrintable(file));
      return 1;
    }
  }
  return 0;
}
