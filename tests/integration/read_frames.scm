;; Reads frame lines on stdin with Guile's own `read` and checks their shape:
;; every datum is (frame <integer> ...), all data on a line share the frame
;; number, (see t) (angle a) (dist d) hold numbers and (object_name n) a
;; symbol. Exits 1 on the first problem; the argument is the expected number
;; of lines.
(use-modules (ice-9 rdelim))

(define expected (string->number (cadr (command-line))))

(define (fail line-no msg datum)
  (format (current-error-port) "line ~a: ~a: ~s~%" line-no msg datum)
  (exit 1))

(define (read-all-data str)
  (let ((port (open-input-string str)))
    (let loop ((acc '()))
      (let ((d (read port)))
        (if (eof-object? d) (reverse acc) (loop (cons d acc)))))))

(define numeric-keys '(see sent angle dist vel conf visible head centroid motion))

(define (check-field line-no field)
  (when (pair? field)
    (let ((key (car field)) (args (cdr field)))
      (cond
       ((memq key numeric-keys)
        (for-each (lambda (a) (unless (real? a) (fail line-no "not a number in field" field))) args))
       ((eq? key 'object_name)
        (unless (and (= (length args) 1) (symbol? (car args))) (fail line-no "bad object_name" field)))
       ((eq? key 'object)
        (for-each (lambda (f) (check-field line-no f)) args))))))

(define objects 0)

(let loop ((line-no 1) (data-count 0))
  (let ((line (read-line)))
    (if (eof-object? line)
        (begin
          (unless (= (- line-no 1) expected)
            (format (current-error-port) "read ~a lines, expected ~a~%" (- line-no 1) expected)
            (exit 1))
          (format #t "guile read ~a lines, ~a frame expressions, ~a objects~%"
                  (- line-no 1) data-count objects)
          (exit 0))
        (let ((data (read-all-data line)))
          (when (null? data) (fail line-no "no datum" line))
          (let ((number (and (pair? (car data)) (pair? (cdar data)) (cadar data))))
            (for-each
             (lambda (d)
               (unless (and (pair? d) (eq? (car d) 'frame) (integer? (cadr d)))
                 (fail line-no "not (frame <integer> ...)" d))
               (unless (= (cadr d) number) (fail line-no "frame numbers differ" d))
               (for-each (lambda (f)
                           (when (and (pair? f) (memq (car f) '(object object_name)))
                             (set! objects (+ objects 1)))
                           (check-field line-no f))
                         (cddr d)))
             data))
          (loop (+ line-no 1) (+ data-count (length data)))))))
